// Momentum balance of the embedded obstacle (issue "The embedded valve"): the total force
// sum_i λ_i on a fixed cylinder equals minus the discrete momentum residual A U - b of the fluid
// equations tested with the unit field e_x (or e_y) on the vertices of the elements that hold the
// multiplier points — to solver precision: the multipliers are the consistent reaction force.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/constrained_solver.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/mesh/structured_mesher.hpp"

using namespace engine;

TEST(MomentumBalance, MultiplierForceEqualsTheTestedMomentumResidual) {
  RectangleMeshParams mp;  // the DFG channel, coarse, Stokes (the identity holds for any operator)
  mp.x1 = 2.2;
  mp.y1 = 0.41;
  mp.h = 0.41 / 16;
  mp.x_refinement = GradedRegion{0.1, 0.3, 3.0, 0.1};
  mp.y_refinement = GradedRegion{0.1, 0.3, 3.0, 0.1};
  const Mesh mesh = make_rectangle(mp);
  const PointLocator locator(mesh);
  FluidParams fluid;
  fluid.eta = 1e-3;
  fluid.viscous_form = ViscousForm::gradient;
  VelocityBoundary inlet{[](const Point& x, double) { return Vector2(1.2 * x.y() * (0.41 - x.y()) / 0.1681, 0.0); }};
  FluidSolver solver(mesh, fluid,
                     {{"left", inlet}, {"right", TractionBoundary{}}, {"bottom", NoSlipBoundary{}}, {"top", NoSlipBoundary{}}});
  const auto circle = circle_polygon(Point(0.2, 0.2), 0.05, 256);
  const SurfaceInterpolation k = interpolate_at(place_points(circle, sample_surface(circle, true, mesh, locator)), mesh, locator);

  // Two Picard iterates so the convection is active in the tested operator.
  ConstrainedSolver constrained;
  ConstrainedSolution s;
  for (int it = 0; it < 2; ++it) {
    solver.assemble_steady();
    s = constrained.solve(solver, k, Eigen::VectorXd::Zero(2 * k.size()), Refactorise::always);
    if (it == 0) solver.accept(s.state, 0.0, s.constraint_power);
  }
  // Residual of the fluid rows (A and b of the last assembly) at the converged (U, λ).
  const Eigen::VectorXd residual = solver.matrix() * s.state - solver.rhs();
  std::set<int> region;
  for (const auto& tri : k.vertices) region.insert(tri.begin(), tri.end());
  const SurfaceLoad load = surface_load(k, s.multipliers, Point(0.2, 0.2));
  for (int c = 0; c < 2; ++c) {
    double tested = 0.0;
    for (int v : region) tested += residual[dof::index(v, c)];
    std::printf("component %d: sum lambda = %.12e, -tested residual = %.12e\n", c, load.force[c], -tested);
    // Both sides are O(1e-2); the solve is accurate to 1e-12 relative (GMRES/refined LU), so
    // 1e-9 of the drag is solver precision with margin.
    EXPECT_NEAR(load.force[c], -tested, 1e-9 * std::abs(load.force.x())) << c;
  }
  EXPECT_GT(load.force.x(), 0.0);  // drag points downstream
}
