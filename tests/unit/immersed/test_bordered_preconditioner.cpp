// The bordered solve of the augmented (u, p, e, λ) system (engine/immersed/bordered_preconditioner:
// GMRES on the fluid block's factorisation bordered by the Schur complement of the surface
// unknowns) against the monolithic LU, on the enriched leaflet at h = 1/16, fixed and moved.
// The whole FSI steps with both solves: tests/verification/test_augmented_solves.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/immersed/constrained_solver.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"

namespace {

using namespace engine;

ChannelMeshParams coarse_channel() {
  ChannelMeshParams p;
  p.h = 1.0 / 16;
  return p;
}

std::vector<Point> leaflet_at(double theta_deg) {
  const Point hinge(2.0, 1.0);
  const double theta = theta_deg * std::numbers::pi / 180.0;
  return {hinge, hinge + 0.8 * Point(std::cos(theta), -std::sin(theta))};
}

struct ValveSystem {
  Mesh mesh;
  PointLocator locator;
  FluidSolver fluid;
  SurfaceSampling sampling;
  ValveSystem()
      : mesh(make_half_channel(coarse_channel())), locator(mesh), fluid(mesh, FluidParams{}, [] {
          ChannelBoundaryOptions bc;
          bc.inlet_pressure = [](double) { return 500.0; };
          return channel_boundaries(bc);
        }()) {
    sampling = sample_surface(leaflet_at(45.0), false, mesh, locator, 1.5);
    // A flow to convect: the Stokes solution through the open channel, then one Oseen step.
    fluid.set_velocity([](const Point& x) { return Vector2(30.0 * x.y() * (2.0 - x.y()), 0.0); }, 0.0);
    fluid.assemble(1e-3, 1e-3);
  }
  SurfaceInterpolation at(double theta_deg) const {
    return interpolate_at(place_points(leaflet_at(theta_deg), sampling), mesh, locator);
  }
};

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(a.lpNorm<Eigen::Infinity>(), 1e-300);
}

// The preconditioner is the exact inverse of [A_f B; C D]: with the fluid block just factorised
// GMRES stops after one or two iterations, and both solves meet the same residual tolerance
// (1e-12 relative), so they agree to the system's conditioning times that (1e-8 allowed).
TEST(AugmentedSolves, BorderedMatchesMonolithicOnAnEnrichedLeaflet) {
  ValveSystem s;
  const SurfaceInterpolation k = s.at(45.0);
  const PressureEnrichment enriched(s.fluid, leaflet_at(45.0), false, EnrichmentParams{});
  ASSERT_GT(enriched.size(), 0);
  const Eigen::VectorXd u_sigma = Eigen::VectorXd::Zero(2 * k.size());
  ConstrainedSolver monolithic(s.fluid.params().linear_solver, AugmentedSolve::monolithic);
  ConstrainedSolver bordered(s.fluid.params().linear_solver, AugmentedSolve::bordered);
  const ConstrainedSolution a = monolithic.solve(s.fluid, k, u_sigma, Refactorise::always, &enriched);
  const ConstrainedSolution b = bordered.solve(s.fluid, k, u_sigma, Refactorise::always, &enriched);
  EXPECT_LT(relative_difference(a.state, b.state), 1e-8);
  EXPECT_LT(relative_difference(a.multipliers, b.multipliers), 1e-8);
  EXPECT_LT(relative_difference(a.enriched_pressure, b.enriched_pressure), 1e-8);
  EXPECT_LE(bordered.counts().krylov_iterations, 2);
  EXPECT_EQ(bordered.counts().factorisations, 1);
}

// The surface moves (45° -> 60°: other cut triangles, other enriched unknowns): the bordered solve
// keeps the fluid block's factorisation, solves only the new columns, and still agrees.
TEST(AugmentedSolves, BorderedFollowsAMovedSurfaceWithoutRefactorising) {
  ValveSystem s;
  ConstrainedSolver bordered(s.fluid.params().linear_solver, AugmentedSolve::bordered);
  ConstrainedSolver monolithic(s.fluid.params().linear_solver, AugmentedSolve::monolithic);
  for (const double theta : {45.0, 60.0}) {
    const SurfaceInterpolation k = s.at(theta);
    const PressureEnrichment enriched(s.fluid, leaflet_at(theta), false, EnrichmentParams{});
    const Eigen::VectorXd u_sigma = Eigen::VectorXd::Constant(2 * k.size(), 0.5);
    const ConstrainedSolution a = monolithic.solve(s.fluid, k, u_sigma, Refactorise::always, &enriched);
    const long columns_before = bordered.counts().column_solves;
    const ConstrainedSolution b = bordered.solve(s.fluid, k, u_sigma, Refactorise::if_needed, &enriched);
    EXPECT_LT(relative_difference(a.state, b.state), 1e-8) << theta;
    EXPECT_LT(relative_difference(a.multipliers, b.multipliers), 1e-8) << theta;
    if (theta == 60.0) {
      EXPECT_GT(bordered.counts().column_solves, columns_before);  // the rows the surface reached
    }
  }
  EXPECT_EQ(bordered.counts().factorisations, 1);
}

// The adaptive solve: bordered when the surface points differ from the last prepare's, monolithic
// while they are the same. Placements 45, 45, 45, 60, 45, 45, 60, 60 degrees (no refactorisation
// asked): the first placement after the start is a move (bordered, the fluid block factorised); a
// rest factorises the augmented matrix once and then reuses it; a move after a rest refactorises
// the fluid block (its LU is as old as the last move), a move after a move does not; a rest after
// a move factorises again, even at the points of the last augmented LU (which missed the fluid's
// refactorisations meanwhile), and at other points. Every solution agrees with the monolithic
// LU's (1e-8, as above).
TEST(AugmentedSolves, AdaptiveSolvesMonolithicAtRestAndBorderedWhileTheSurfaceMoves) {
  ValveSystem s;
  ConstrainedSolver adaptive(s.fluid.params().linear_solver, AugmentedSolve::adaptive);
  ConstrainedSolver monolithic(s.fluid.params().linear_solver, AugmentedSolve::monolithic);
  struct Expected {
    double theta;
    long factorisations, monolithic_prepares;
  };
  const Expected placements[] = {{45.0, 1, 0}, {45.0, 2, 1}, {45.0, 2, 2}, {60.0, 3, 2},
                                 {45.0, 3, 2}, {45.0, 4, 3}, {60.0, 5, 3}, {60.0, 6, 4}};
  for (const auto& [theta, factorisations, monolithic_prepares] : placements) {
    const SurfaceInterpolation k = s.at(theta);
    const PressureEnrichment enriched(s.fluid, leaflet_at(theta), false, EnrichmentParams{});
    const Eigen::VectorXd u_sigma = Eigen::VectorXd::Constant(2 * k.size(), 0.5);
    const ConstrainedSolution a = monolithic.solve(s.fluid, k, u_sigma, Refactorise::always, &enriched);
    const ConstrainedSolution b = adaptive.solve(s.fluid, k, u_sigma, Refactorise::if_needed, &enriched);
    EXPECT_LT(relative_difference(a.state, b.state), 1e-8) << theta;
    EXPECT_LT(relative_difference(a.multipliers, b.multipliers), 1e-8) << theta;
    EXPECT_LT(relative_difference(a.enriched_pressure, b.enriched_pressure), 1e-8) << theta;
    EXPECT_EQ(adaptive.counts().factorisations, factorisations) << theta;
    EXPECT_EQ(adaptive.counts().monolithic_prepares, monolithic_prepares) << theta;
  }
  // A refresh (a checkpoint's) forgets the last points: the next placement counts as a move.
  adaptive.request_refactorisation();
  const SurfaceInterpolation k = s.at(45.0);
  const PressureEnrichment enriched(s.fluid, leaflet_at(45.0), false, EnrichmentParams{});
  adaptive.solve(s.fluid, k, Eigen::VectorXd::Zero(2 * k.size()), Refactorise::if_needed, &enriched);
  EXPECT_EQ(adaptive.counts().monolithic_prepares, 4);
  EXPECT_EQ(adaptive.counts().factorisations, 7);
}

}  // namespace
