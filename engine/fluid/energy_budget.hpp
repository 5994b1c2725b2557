#pragma once
// Energy bookkeeping of one fluid step (SPEC §3), per unit depth [erg/(s cm)], each term
// evaluated from the very matrices the scheme solved, tested with v = u^{n+1}, q = p^{n+1}.
#include <string>
#include <utility>
#include <vector>

namespace engine {

// What crosses one tagged boundary during the step. Signs: flow_rate and kinetic_flux are
// outward; traction_power and reaction_power are work done ON the fluid.
struct BoundaryFlux {
  std::string tag;
  double flow_rate = 0.0;        // int u^{n+1} . n                       [cm^2/s]
  double traction_power = 0.0;   // int h . u^{n+1}, h the imposed traction
  double reaction_power = 0.0;   // sum over Dirichlet dofs of u_i r_i (work of the reaction forces)
  // w the advecting velocity (u^n; BDF2: 2 u^n - u^{n-1})
  double kinetic_flux = 0.0;     // rho/2 int (w . n) |u^{n+1}|^2     (what the Temam form carries out)
  double backflow_dissipation = 0.0;  // -rho/2 int min(w . n, 0) |u^{n+1}|^2 >= 0

  // Net mechanical power put into the fluid through this boundary.
  double power_in() const { return traction_power + reaction_power - kinetic_flux; }
};

struct EnergyBudget {
  double kinetic_energy = 0.0;          // E_k^{n+1} = rho/2 |u|^2 integrated (consistent mass)
  double kinetic_energy_rate = 0.0;     // (E_k^{n+1} - E_k^n)/dt
  // BDF2: (E_h^{n+1} - E_h^n)/dt of its history energy E_h = rho/4 (|2 u^{n+1} - u^n|^2 - |u^{n+1}|^2),
  // which telescopes over a run and vanishes with dt; 0 with Euler.
  double history_energy_rate = 0.0;
  double viscous_dissipation = 0.0;     // P_visc
  double pressure_stabilisation = 0.0;  // S(p, p) >= 0 over the triangles not cut by an enriched surface
  // S(p, p) of the enriched pressure on the sub-triangles of the cut triangles, per side (side 0:
  // level set < 0, side 1: >= 0; engine/immersed/pressure_enrichment.hpp); 0 without enrichment.
  double pressure_stabilisation_cut_minus = 0.0;
  double pressure_stabilisation_cut_plus = 0.0;
  double supg_work = 0.0;               // supg(w; u, p, u) (sign-indefinite)
  // D_time >= 0: rho/(2 dt) |u^{n+1} - u^n|^2 (Euler), rho/(4 dt) |u^{n+1} - 2 u^n + u^{n-1}|^2 (BDF2)
  double time_dissipation = 0.0;
  double constraint_power = 0.0;        // P_valve: power given by the fluid to an embedded surface
  std::vector<BoundaryFlux> boundaries;

  double backflow_dissipation() const {
    double sum = 0.0;
    for (const auto& b : boundaries) sum += b.backflow_dissipation;
    return sum;
  }
  double boundary_power_in() const {
    double sum = 0.0;
    for (const auto& b : boundaries) sum += b.power_in();
    return sum;
  }
  // The whole S(p, p): uncut triangles and both sides of the cut ones.
  double pressure_stabilisation_total() const {
    return pressure_stabilisation + pressure_stabilisation_cut_minus + pressure_stabilisation_cut_plus;
  }
  double stabilisation_dissipation() const { return pressure_stabilisation_total() + supg_work; }
  // D_time + D_stab + D_backflow: what the discretisation dissipates beyond P_visc.
  double numerical_dissipation() const {
    return time_dissipation + stabilisation_dissipation() + backflow_dissipation();
  }
  // P_num: what the named terms leave unexplained; zero to solver precision.
  double residual() const {
    return boundary_power_in() - kinetic_energy_rate - history_energy_rate - viscous_dissipation -
           constraint_power - numerical_dissipation();
  }
  const BoundaryFlux* boundary(const std::string& tag) const {
    for (const auto& b : boundaries)
      if (b.tag == tag) return &b;
    return nullptr;
  }
};

// What an enriched pressure adds to the fluid's own budget (FluidSolver::accept): its
// whole-triangle S_K(p, p) of the nodal pressure on the cut triangles is replaced by the per-side
// sums, the SUPG work gains the jump's pressure gradient, and the Dirichlet reactions their
// enriched part (per boundary index, in the order of the fluid's boundaries).
struct EnergyCorrection {
  double stabilisation_replaced = 0.0;
  double stabilisation_cut_minus = 0.0;
  double stabilisation_cut_plus = 0.0;
  double supg_work = 0.0;
  std::vector<std::pair<int, double>> reaction_power;
};

}  // namespace engine
