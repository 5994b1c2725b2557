#pragma once
// DFG benchmark 2D-1 (Schäfer & Turek 1996; INDICES-REFERENCE B1): channel [0, 2.2] x [0, 0.41],
// cylinder centre (0.2, 0.2), D = 0.1, rho = 1, nu = 1e-3, parabolic inflow U_m = 0.3 (Re = 20),
// do-nothing outflow (gradient form), steady. The cylinder is a closed embedded polygon; drag
// and lift come from the multipliers, c = 2 F / (rho U_mean^2 D), U_mean = 0.2.
#include <cmath>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/constrained_solver.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/immersed/pressure_enrichment.hpp"
#include "engine/mesh/structured_mesher.hpp"

namespace test_support {

struct DfgResult {
  double drag_coefficient = 0, lift_coefficient = 0;
  double pressure_difference = 0;  // p(0.15, 0.2) - p(0.25, 0.2)
  int vertices = 0, points = 0, picard_iterations = 0;
  double residual_ratio = 0;       // |P_num| / P_visc at convergence
  int enriched = 0;                // enriched pressure unknowns (inside/outside of the polygon)
  double stabilisation_ratio = 0;  // S(p, p) / P_visc
};

// h: base mesh size; refinement: factor in the box [0.1, 0.3]^2 around the cylinder.
// enrichment: the pressure across the cylinder (default none: the paper's method); with
// heaviside the front and back pressures are the outside side's (PressureEnrichment::pressure_at).
inline DfgResult dfg_2d1(double h, double refinement, double spacing_factor = 1.5,
                         engine::EnrichmentParams enrichment = {engine::PressureJump::none}) {
  using namespace engine;
  RectangleMeshParams mp;
  mp.x1 = 2.2;
  mp.y1 = 0.41;
  mp.h = h;
  mp.x_refinement = GradedRegion{0.1, 0.3, refinement, 0.1};
  mp.y_refinement = GradedRegion{0.1, 0.3, refinement, 0.1};
  const Mesh mesh = make_rectangle(mp);
  const PointLocator locator(mesh);
  FluidParams fluid;
  fluid.eta = 1e-3;
  fluid.viscous_form = ViscousForm::gradient;
  VelocityBoundary inlet{[](const Point& x, double) {
    return Vector2(4.0 * 0.3 * x.y() * (0.41 - x.y()) / (0.41 * 0.41), 0.0);
  }};
  FluidSolver solver(mesh, fluid,
                     {{"left", inlet}, {"right", TractionBoundary{}}, {"bottom", NoSlipBoundary{}}, {"top", NoSlipBoundary{}}});
  const std::vector<Point> circle = circle_polygon(Point(0.2, 0.2), 0.05, 512);
  const SurfaceSampling sampling = sample_surface(circle, true, mesh, locator, spacing_factor);
  const SurfaceInterpolation k = interpolate_at(place_points(circle, sampling), mesh, locator);
  check_multiplier_conditioning(k, solver.is_dirichlet());
  ConstrainedSolver constrained;
  const Eigen::VectorXd u_sigma = Eigen::VectorXd::Zero(2 * k.size());
  DfgResult r;
  r.vertices = mesh.num_vertices();
  r.points = k.size();
  ConstrainedSolution s;
  PressureEnrichment enriched;
  for (int it = 1; it <= 100; ++it) {  // Picard on the convection
    solver.assemble_steady();
    enriched = PressureEnrichment(solver, circle, true, enrichment);
    s = constrained.solve(solver, k, u_sigma, it % 10 == 1 ? Refactorise::always : Refactorise::if_needed, &enriched);
    double change = 0, size = 0;
    for (int i = 0; i < s.state.size(); i += 3) {
      change = std::max(change, std::abs(s.state[i] - solver.state()[i]) + std::abs(s.state[i + 1] - solver.state()[i + 1]));
      size = std::max(size, std::abs(s.state[i]));
    }
    const EnergyBudget& e = solver.accept(s.state, 0.0, s.constraint_power, &s.energy_correction);
    r.picard_iterations = it;
    r.residual_ratio = std::abs(e.residual()) / e.viscous_dissipation;
    r.stabilisation_ratio = e.pressure_stabilisation_total() / e.viscous_dissipation;
    if (change <= 1e-10 * size) break;
  }
  const SurfaceLoad load = surface_load(k, s.multipliers, Point(0.2, 0.2));
  const double scale = 0.5 * 1.0 * 0.2 * 0.2 * 0.1;
  r.drag_coefficient = load.force.x() / scale;
  r.lift_coefficient = load.force.y() / scale;
  r.enriched = enriched.size();
  // Just outside the surface (1e-6 D): the outside side's pressure.
  const auto pressure_at = [&](const Point& x) {
    const Point outside = Point(0.2, 0.2) + (x - Point(0.2, 0.2)) * (1.0 + 2e-5);
    return *enriched.pressure_at(mesh, locator, s.state, s.enriched_pressure, outside);
  };
  r.pressure_difference = pressure_at(Point(0.15, 0.2)) - pressure_at(Point(0.25, 0.2));
  return r;
}

}  // namespace test_support
