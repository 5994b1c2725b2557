// Point location on structured meshes: found triangles, barycentric weights, points outside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "engine/mesh/point_locator.hpp"
#include "engine/mesh/structured_mesher.hpp"

namespace engine {
namespace {

// [0, 2] x [0, 1] with spacing h.
Mesh rectangle_mesh(double h) {
  RectangleMeshParams params;
  params.x1 = 2.0;
  params.h = h;
  return make_rectangle(params);
}

ChannelMeshParams sinus_channel(double h) {
  ChannelMeshParams params;
  params.h = h;
  params.wall_profile = sinus_wall();
  return params;
}

double linear_function(const Point& p) { return 1.5 + 2.0 * p.x() - 3.0 * p.y(); }

// Checks that `location` is a valid location of p: a triangle, weights >= 0 summing to 1, that
// reproduce p and interpolate a linear function exactly. 1e-12: weights of O(1) times
// coordinates of O(1)-O(6), a few roundings each.
void expect_located(const Mesh& mesh, const std::optional<PointLocation>& location,
                    const Point& p) {
  ASSERT_TRUE(location.has_value()) << "not found: (" << p.x() << ", " << p.y() << ")";
  ASSERT_GE(location->triangle, 0);
  ASSERT_LT(location->triangle, mesh.num_triangles());
  const auto& triangle = mesh.triangles[location->triangle];
  double sum = 0.0, interpolated = 0.0;
  Point reconstructed = Point::Zero();
  for (int k = 0; k < 3; ++k) {
    const double weight = location->barycentric[k];
    EXPECT_GE(weight, 0.0);
    sum += weight;
    interpolated += weight * linear_function(mesh.vertices[triangle[k]]);
    reconstructed += weight * mesh.vertices[triangle[k]];
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);  // renormalised: rounding of three additions
  EXPECT_NEAR(interpolated, linear_function(p), 1e-12);
  EXPECT_NEAR((reconstructed - p).norm(), 0.0, 1e-12);
}

// The wall height of the mesh at x: linear interpolation of the wall vertices (the mesh boundary
// is the polygon through them, below the curved profile between nodes).
double polygon_wall(const Mesh& mesh, double x) {
  for (const auto& edge : mesh.boundary_edges) {
    if (edge.tag != mesh.tag("wall")) continue;
    const Point& right = mesh.vertices[edge.v[0]];
    const Point& left = mesh.vertices[edge.v[1]];
    if (x >= left.x() && x <= right.x()) {
      return left.y() + (right.y() - left.y()) * (x - left.x()) / (right.x() - left.x());
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Random points strictly inside the channel, from a fixed seed so failures are reproducible.
void expect_random_points_found(const Mesh& mesh, double length, int count) {
  const PointLocator locator(mesh);
  std::mt19937 generator(20240521);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < count; ++k) {
    const double x = length * unit(generator);
    const Point p(x, polygon_wall(mesh, x) * unit(generator));
    expect_located(mesh, locator.locate(p), p);
  }
}

TEST(PointLocator, RandomPointsInARectangleInterpolateLinearFunctionsExactly) {
  const Mesh mesh = rectangle_mesh(0.05);
  const PointLocator locator(mesh);
  std::mt19937 generator(12345);
  std::uniform_real_distribution<double> x(0.0, 2.0), y(0.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const Point p(x(generator), y(generator));
    expect_located(mesh, locator.locate(p), p);
  }
}

TEST(PointLocator, FindsVerticesAndEdgeMidpoints) {
  const Mesh mesh = make_half_channel(sinus_channel(0.1));
  const PointLocator locator(mesh);
  for (const Point& vertex : mesh.vertices) expect_located(mesh, locator.locate(vertex), vertex);
  for (const auto& triangle : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Point midpoint =
          0.5 * (mesh.vertices[triangle[k]] + mesh.vertices[triangle[(k + 1) % 3]]);
      expect_located(mesh, locator.locate(midpoint), midpoint);
    }
  }
}

TEST(PointLocator, PointsOutsideAreNotFound) {
  const Mesh mesh = rectangle_mesh(0.1);
  const PointLocator locator(mesh);
  for (const Point& p : {Point(-0.1, 0.5), Point(2.1, 0.5), Point(1.0, 1.0001), Point(1.0, -1e-6),
                         Point(50.0, -50.0), Point(std::nan(""), 0.5)}) {
    EXPECT_FALSE(locator.locate(p).has_value()) << p.transpose();
  }
}

TEST(PointLocator, PointsOutsideWithinTheToleranceAreFound) {
  const Mesh mesh = rectangle_mesh(0.1);
  const PointLocator locator(mesh);
  // 1e-12 outside, below the documented tolerance 1e-10 * 2 (the box size): clamped onto the edge.
  for (const Point& p : {Point(-1e-12, 0.37), Point(2.0 + 1e-12, 0.61), Point(0.73, 1.0 + 1e-12),
                         Point(1.33, -1e-12), Point(-1e-12, -1e-12)}) {
    const auto location = locator.locate(p);
    ASSERT_TRUE(location.has_value()) << p.transpose();
    EXPECT_EQ(
        std::min({location->barycentric[0], location->barycentric[1], location->barycentric[2]}),
        0.0);
  }
}

TEST(PointLocator, SinusChannelWithCurvedWall) {
  const Mesh mesh = make_half_channel(sinus_channel(1.0 / 16.0));
  expect_random_points_found(mesh, 6.0, 10000);
  const PointLocator locator(mesh);
  // Above the straight wall but inside the bounding box (the sinus reaches 1.35).
  EXPECT_FALSE(locator.locate(Point(5.0, 1.0 + 1e-6)).has_value());
  EXPECT_FALSE(locator.locate(Point(0.5, 1.2)).has_value());
  // Between the chord of a wall edge and the curve above it: outside the mesh.
  const double x = 2.8 + 1.0 / 32.0;
  EXPECT_FALSE(locator.locate(Point(x, polygon_wall(mesh, x) + 1e-6)).has_value());
  expect_located(mesh, locator.locate(Point(x, polygon_wall(mesh, x))),
                 Point(x, polygon_wall(mesh, x)));
}

TEST(PointLocator, GradedChannel) {
  ChannelMeshParams params = sinus_channel(1.0 / 16.0);
  params.x_refinement =
      GradedRegion{.begin = 2.0, .end = 3.6, .refinement = 4.0, .transition = 0.5};
  params.y_refinement =
      GradedRegion{.begin = 0.5, .end = 1.0, .refinement = 3.0, .transition = 0.2};
  const Mesh mesh = make_half_channel(params);
  expect_random_points_found(mesh, 6.0, 10000);
}

}  // namespace
}  // namespace engine
