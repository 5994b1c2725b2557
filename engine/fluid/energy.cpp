// Energy budget of a step (SPEC §3): every term is the discrete momentum equation tested with
// v = u^{n+1} (and continuity with q = p^{n+1}), split by origin, from the same element kernels
// and boundary quadrature the assembly used. Whatever the split leaves is P_num.
#include <algorithm>

#include "engine/fluid/boundary_quadrature.hpp"
#include "engine/fluid/fluid_solver.hpp"

namespace engine {

EnergyBudget FluidSolver::evaluate_energy(const Eigen::VectorXd& u_new, const Eigen::VectorXd& u_old,
                                          double inv_dt, double constraint_power) const {
  EnergyBudget e;
  e.constraint_power = constraint_power;
  const KernelParams kp = kernel_params(inv_dt);
  ElementTerms terms;
  double energy_old = 0.0, difference_norm = 0.0;
  for (int t = 0; t < mesh_.num_triangles(); ++t) {
    const auto& tri = mesh_.triangles[t];
    std::array<Vector2, 3> w;
    Vector9 now, before;
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 3; ++c) {
        now[3 * a + c] = u_new[dof::index(tri[a], c)];
        before[3 * a + c] = c < 2 ? u_old[dof::index(tri[a], c)] : 0.0;
      }
      w[a] = Vector2(before[3 * a], before[3 * a + 1]);
    }
    const auto k = P1Triangle::of(mesh_, t);
    element_terms(k, w, kp, terms);
    e.viscous_dissipation += now.dot(terms.viscous * now);
    e.pressure_stabilisation += now.dot(terms.pressure_stabilisation * now);
    const Vector9 change = now - before;  // pressure entries unused by the velocity-only matrices
    e.supg_work += now.dot(terms.supg_time * change + terms.supg_rest * now);
    // Kinetic energies and |u^{n+1} - u^n|^2 with the consistent mass matrix (time = rho/dt M).
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double m = mass_entry(k.area, a, b);
        for (int i = 0; i < 2; ++i) {
          e.kinetic_energy += 0.5 * params_.rho * m * now[3 * a + i] * now[3 * b + i];
          energy_old += 0.5 * params_.rho * m * before[3 * a + i] * before[3 * b + i];
          difference_norm += m * change[3 * a + i] * change[3 * b + i];
        }
      }
  }
  e.kinetic_energy_rate = (e.kinetic_energy - energy_old) * inv_dt;
  e.time_dissipation = 0.5 * params_.rho * inv_dt * difference_norm;

  e.boundaries.resize(boundaries_.size());
  for (std::size_t k = 0; k < boundaries_.size(); ++k) e.boundaries[k].tag = boundaries_[k].tag;
  for (const auto& edge : mesh_.boundary_edges) {
    const int k = boundary_of_tag_[edge.tag];
    auto& flux = e.boundaries[k];
    const EdgeQuadrature q(mesh_, edge);
    flux.flow_rate += q.flow_rate(u_new, edge);
    const auto* traction = std::get_if<TractionBoundary>(&boundaries_[k].condition);
    const double pressure = traction && traction->pressure ? traction->pressure(time_of_assembly_) : 0.0;
    for (const auto& g : q.points) {
      const Vector2 u = q.value(u_new, g, edge);
      const double w_n = q.value(u_old, g, edge).dot(q.normal);
      if (params_.convection) flux.kinetic_flux += 0.5 * params_.rho * g.weight * w_n * u.squaredNorm();
      if (!traction) continue;
      Vector2 h = -pressure * q.normal;
      if (traction->traction) h += traction->traction(g.x, time_of_assembly_);
      flux.traction_power += g.weight * h.dot(u);
      if (traction->backflow_stabilisation && params_.convection)
        flux.backflow_dissipation += -0.5 * params_.rho * g.weight * std::min(w_n, 0.0) * u.squaredNorm();
    }
  }

  // Reactions at Dirichlet dofs: r = (A_original U - b_original) restricted to those rows.
  std::vector<double> reaction(dirichlet_.size());
  for (std::size_t s = 0; s < dirichlet_.size(); ++s) reaction[s] = -dirichlet_rhs_[s];
  for (const auto& entry : dirichlet_rows_) reaction[entry.slot] += entry.value * u_new[entry.column];
  for (std::size_t s = 0; s < dirichlet_.size(); ++s)
    e.boundaries[dirichlet_[s].boundary].reaction_power += u_new[dirichlet_[s].dof] * reaction[s];
  return e;
}

}  // namespace engine
