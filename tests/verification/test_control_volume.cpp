// Control-volume momentum balance of the embedded cylinder (DFG channel, steady Stokes):
// the multiplier force sum_i λ_i against F_cv = ∮_∂V (σ n - ρ u (u.n)) ds over a box V around the
// cylinder, σ = -p I + η (∇u + ∇u^T) from the P1 fields of the elements inside V. The two agree
// to discretisation error; the table gives the observed order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/fem/p1_triangle.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/constrained_solver.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/mesh/structured_mesher.hpp"

using namespace engine;

namespace {

struct Balance {
  double multiplier_drag, contour_drag;
  int vertices;
};

Balance solve(double refinement) {
  RectangleMeshParams mp;
  mp.x1 = 2.2;
  mp.y1 = 0.41;
  mp.h = 0.41 / 16;
  mp.x_refinement = GradedRegion{0.05, 0.35, refinement, 0.1};
  mp.y_refinement = GradedRegion{0.05, 0.35, refinement, 0.1};
  const Mesh mesh = make_rectangle(mp);
  const PointLocator locator(mesh);
  FluidParams fluid;
  fluid.eta = 1e-3;
  fluid.convection = false;
  VelocityBoundary inlet{[](const Point& x, double) { return Vector2(1.2 * x.y() * (0.41 - x.y()) / 0.1681, 0.0); }};
  FluidSolver solver(mesh, fluid,
                     {{"left", inlet}, {"right", TractionBoundary{}}, {"bottom", NoSlipBoundary{}}, {"top", NoSlipBoundary{}}});
  const auto circle = circle_polygon(Point(0.2, 0.2), 0.05, 512);
  const SurfaceInterpolation k = interpolate_at(place_points(circle, sample_surface(circle, true, mesh, locator)), mesh, locator);
  solver.assemble_steady();
  ConstrainedSolver constrained;
  const ConstrainedSolution s = constrained.solve(solver, k, Eigen::VectorXd::Zero(2 * k.size()), Refactorise::always);
  const SurfaceLoad load = surface_load(k, s.multipliers, Point(0.2, 0.2));

  // The box: the mesh lines nearest to [0.1, 0.3] x [0.1, 0.3] (cells inside the refined region).
  const auto xs = graded_nodes(0.0, 2.2, mp.h, mp.x_refinement), ys = graded_nodes(0.0, 0.41, mp.h, mp.y_refinement);
  const auto nearest = [](const std::vector<double>& nodes, double v) {
    return *std::min_element(nodes.begin(), nodes.end(), [v](double a, double b) { return std::abs(a - v) < std::abs(b - v); });
  };
  const double x0 = nearest(xs, 0.1), x1 = nearest(xs, 0.3), y0 = nearest(ys, 0.1), y1 = nearest(ys, 0.3);
  const auto on = [](double a, double b) { return std::abs(a - b) < 1e-12; };
  double drag = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Point c = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    if (c.x() < x0 || c.x() > x1 || c.y() < y0 || c.y() > y1) continue;  // elements inside V
    const P1Triangle geometry = P1Triangle::of(mesh, t);
    Eigen::Matrix2d grad = Eigen::Matrix2d::Zero();
    for (int a = 0; a < 3; ++a)
      grad += Eigen::Vector2d(s.state[3 * tri[a]], s.state[3 * tri[a] + 1]) * geometry.gradient[a].transpose();
    for (int a = 0; a < 3; ++a) {
      const Point& p = mesh.vertices[tri[a]];
      const Point& q = mesh.vertices[tri[(a + 1) % 3]];
      Eigen::Vector2d n;
      if (on(p.x(), x0) && on(q.x(), x0)) n = {-1, 0};
      else if (on(p.x(), x1) && on(q.x(), x1)) n = {1, 0};
      else if (on(p.y(), y0) && on(q.y(), y0)) n = {0, -1};
      else if (on(p.y(), y1) && on(q.y(), y1)) n = {0, 1};
      else continue;
      // σ n with P1 pressure (linear along the edge: midpoint exact) and the element's gradient.
      const double p_mid = 0.5 * (s.state[3 * tri[a] + 2] + s.state[3 * tri[(a + 1) % 3] + 2]);
      const Eigen::Vector2d traction = -p_mid * n + fluid.eta * (grad + grad.transpose()) * n;
      drag += (q - p).norm() * traction.x();
    }
  }
  return {load.force.x(), drag, mesh.num_vertices()};
}

}  // namespace

TEST(ControlVolume, MultiplierForceMatchesTheContourBalance) {
  std::vector<double> gaps;
  for (double refinement : {2.0, 4.0, 8.0}) {
    const Balance b = solve(refinement);
    gaps.push_back(std::abs(b.multiplier_drag - b.contour_drag) / b.multiplier_drag);
    std::printf("refinement %g (%d vertices): sum lambda_x = %.6e, contour = %.6e, relative gap %.3e\n", refinement,
                b.vertices, b.multiplier_drag, b.contour_drag, gaps.back());
  }
  std::printf("observed orders of the gap: %.2f, %.2f\n", std::log2(gaps[0] / gaps[1]), std::log2(gaps[1] / gaps[2]));
  // Discretisation error only: the gap must fall with h (a bookkeeping error would not).
  EXPECT_LT(gaps[1], gaps[0]);
  EXPECT_LT(gaps[2], gaps[1]);
}
