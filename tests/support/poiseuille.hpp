#pragma once
// Steady plane Poiseuille flow in the half channel [0, L] x [0, 1] (axis y = 0, wall y = 1),
// driven by a pressure drop G L: u = G/(2 eta) (1 - y^2), p = G (L - x).
#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "support/fem_norms.hpp"

namespace test_support {

using namespace engine;

struct PoiseuilleCase {
  double length = 2.0;
  // G [dyn/cm^3] and eta = 0.3: u_max = G/(2 eta) = 1.5 cm/s, Re = u_max/nu = 5. At this Re the
  // SUPG parameter is in its viscous regime (tau ~ h^2/(4 nu)) on h <= 1/8, where the P1 SUPG
  // residual's missing -eta Lap(u) costs O(h^2) only; the Re = 50 table (first order before
  // h = 1/64) is in test_poiseuille_long.cpp and docs/validation.md.
  double gradient = 0.9;
  FluidParams fluid = [] {
    FluidParams f;
    f.eta = 0.3;
    return f;
  }();
  bool exact_traction = false;  // symmetric form: impose sigma n of the exact solution
  bool zero_tangential = false;  // u_y = 0 on inlet and outlet (exact for this flow)

  Vector2 exact(const Point& x) const { return {gradient / (2 * fluid.eta) * (1 - x.y() * x.y()), 0.0}; }

  std::vector<BoundarySpec> boundaries() const {
    TractionBoundary inlet, outlet;
    inlet.zero_tangential_velocity = outlet.zero_tangential_velocity = zero_tangential;
    inlet.pressure = [p = gradient * length](double) { return p; };
    if (exact_traction) {
      // sigma n with sigma = -p I + eta (grad u + grad u^T): tangential part -+ eta du_x/dy = +- G y.
      inlet.traction = [G = gradient](const Point& x, double) { return Vector2(0.0, G * x.y()); };
      outlet.traction = [G = gradient](const Point& x, double) { return Vector2(0.0, -G * x.y()); };
    }
    return {{"inlet", inlet}, {"outlet", outlet}, {"wall", NoSlipBoundary{}}, {"axis", SymmetryBoundary{}}};
  }
};

struct Solution {
  double l2_error;
  double relative_l2_error;
  double flow_rate;
  double max_pressure_error;
  double stabilisation_share;  // S(p, p) / P_visc of the solution
  int iterations;              // of the steady solve
  long factorisations;         // of the steady solve
  long direct_solves;
};

inline Solution solve(const PoiseuilleCase& c, double h) {
  ChannelMeshParams mp;
  mp.length = c.length;
  mp.h = h;
  const Mesh mesh = make_half_channel(mp);
  FluidSolver solver(mesh, c.fluid, c.boundaries());
  SteadyParams steady;
  steady.tolerance = 1e-12;
  const SteadyResult r = solver.solve_steady(steady);
  const auto exact = [&](const Point& x) { return c.exact(x); };
  Solution s;
  s.l2_error = test_support::velocity_l2_error(mesh, solver.state(), exact);
  s.relative_l2_error = s.l2_error / test_support::velocity_l2_norm(mesh, exact);
  s.flow_rate = -solver.flow_rate("inlet");
  s.stabilisation_share = solver.energy().pressure_stabilisation / solver.energy().viscous_dissipation;
  s.iterations = r.iterations;
  s.factorisations = solver.solver_counts().factorisations;
  s.direct_solves = solver.solver_counts().direct_solves;
  const auto p = solver.pressure();
  s.max_pressure_error = 0.0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    s.max_pressure_error =
        std::max(s.max_pressure_error, std::abs(p[v] - c.gradient * (c.length - mesh.vertices[v].x())));
  return s;
}

}  // namespace test_support
