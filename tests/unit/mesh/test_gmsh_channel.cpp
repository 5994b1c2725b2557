// The half channel meshed by Gmsh and refined in the leaflet's sweep (engine/mesh/gmsh_channel):
// exact geometry and tags, the cell sizes asked for, the profile wall, determinism (a restart
// rebuilds the mesh) and named errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/mesh/gmsh_channel.hpp"
#include "engine/mesh/structured_mesher.hpp"

namespace engine {
namespace {

ChannelMeshParams refined_channel(double h, double refinement) {
  ChannelMeshParams p;
  p.length = 6.0;
  p.height = 1.0;
  p.h = h;
  p.leaflet_region = LeafletRegion{.hinge = Point(2.0, 1.0), .length = 0.8, .margin = 0.1, .refinement = refinement};
  return p;
}

double boundary_length(const Mesh& mesh, const std::string& name) {
  double length = 0.0;
  for (const auto& e : mesh.boundary_edges)
    if (e.tag == mesh.tag(name)) length += (mesh.vertices[e.v[1]] - mesh.vertices[e.v[0]]).norm();
  return length;
}

bool has_vertex(const Mesh& mesh, const Point& p) {
  for (const auto& v : mesh.vertices)
    if ((v - p).norm() < 1e-12) return true;
  return false;
}

TEST(GmshChannel, DistanceToTheSweepIsTheQuarterDiscs) {
  const LeafletRegion r{.hinge = Point(2.0, 1.0), .length = 0.8};
  EXPECT_EQ(distance_to_sweep(Point(2.3, 0.7), r), 0.0);                 // inside
  EXPECT_NEAR(distance_to_sweep(Point(1.9, 0.5), r), 0.1, 1e-15);        // upstream of the closed leaflet
  EXPECT_NEAR(distance_to_sweep(Point(2.0, 0.1), r), 0.1, 1e-15);        // in the gap under the tip
  EXPECT_NEAR(distance_to_sweep(Point(3.0, 1.0), r), 0.2, 1e-15);        // past the open tip, on the wall
  EXPECT_NEAR(distance_to_sweep(Point(2.0 + 0.6, 1.0 - 0.8), r), 0.2, 1e-15);  // beyond the arc (|d| = 1)
  EXPECT_NEAR(distance_to_sweep(Point(2.4, 1.1), r), 0.1, 1e-15);        // above the hinge (a sinus)
  EXPECT_NEAR(distance_to_sweep(Point(1.7, 0.0), r), std::hypot(0.3, 0.2), 1e-15);  // below-upstream corner
  EXPECT_NEAR(leaflet_region_size(Point(2.0, 0.15), 0.1, {.hinge = Point(2.0, 1.0), .length = 0.8, .margin = 0.1,
                                                          .refinement = 4.0, .growth = 0.2}),
              0.025, 1e-15);  // within the margin
}

// The domain and its boundaries are exact (straight sides), the hinge is a vertex, the sweep has
// cells of about h / refinement and the far field of about h, at far fewer vertices than a
// uniformly fine mesh. Tolerances: areas and lengths to rounding (1e-12); cell sizes against the
// size asked for within the factor Gmsh's frontal mesher keeps (measured: largest side in the sweep
// 1.14 h/r, far-field sides 0.73–1.16 h; allowed 0.5–1.6).
TEST(GmshChannel, FlatChannelIsExactAndRefinedInTheSweep) {
  const double h = 1.0 / 16.0, refinement = 4.0;
  const ChannelMeshParams params = refined_channel(h, refinement);
  const Mesh mesh = make_half_channel(params);
  double area = 0.0, fine_max = 0.0, far_min = 1e9, far_max = 0.0;
  const LeafletRegion& region = *params.leaflet_region;
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    area += mesh.area(t);
    const auto& k = mesh.triangles[t];
    const Point c = (mesh.vertices[k[0]] + mesh.vertices[k[1]] + mesh.vertices[k[2]]) / 3.0;
    const double side = mesh.cell_size(t) / std::sqrt(std::sqrt(3.0) / 2.0);  // equilateral side
    if (distance_to_sweep(c, region) == 0.0) fine_max = std::max(fine_max, side);
    if (c.x() > 4.5) {
      far_min = std::min(far_min, side);
      far_max = std::max(far_max, side);
    }
  }
  EXPECT_NEAR(area, 6.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "inlet"), 1.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "outlet"), 1.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "wall"), 6.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "axis"), 6.0, 1e-12);
  EXPECT_TRUE(has_vertex(mesh, Point(2.0, 1.0)));
  std::printf("largest side in the sweep %.3f h/r, far field sides %.3f..%.3f h, %d vertices\n",
              fine_max / (h / refinement), far_min / h, far_max / h, mesh.num_vertices());
  EXPECT_LT(fine_max, 1.6 * h / refinement);
  EXPECT_GT(far_min, 0.5 * h);
  EXPECT_LT(far_max, 1.6 * h);
  // A uniform mesh of cells h / refinement would have about (96 * 4 + 1) * (16 * 4 + 1) = 25 025.
  EXPECT_LT(mesh.num_vertices(), 25025 / 3);
  RecordProperty("vertices", mesh.num_vertices());
}

TEST(GmshChannel, SameInputSameMesh) {
  const Mesh a = make_half_channel(refined_channel(1.0 / 8.0, 2.0));
  const Mesh b = make_half_channel(refined_channel(1.0 / 8.0, 2.0));
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  ASSERT_EQ(a.triangles, b.triangles);
  for (int v = 0; v < a.num_vertices(); ++v) EXPECT_EQ(a.vertices[v], b.vertices[v]);
}

// The sinus wall of Test 2: every wall node on the profile (to rounding), and the area within
// the chords' bound of the profile's integral: each chord of length dx cuts dx^3 |y''| / 12, so
// the whole wall at most h^2 / 12 times the integral of |y''|, which is 4 max|y'| = 4 a pi / l_s
// (8.9e-4 at h = 1/16; measured 1.4e-4).
TEST(GmshChannel, ProfileWallFollowsTheSinus) {
  ChannelMeshParams p = refined_channel(1.0 / 16.0, 2.0);
  p.wall_profile = sinus_wall();
  const Mesh mesh = make_half_channel(p);
  double worst = 0.0;
  for (int v : mesh.boundary_vertices(mesh.tag("wall")))
    worst = std::max(worst, std::abs(mesh.vertices[v].y() - p.wall_profile(mesh.vertices[v].x())));
  EXPECT_LT(worst, 1e-14);
  double area = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) area += mesh.area(t);
  const double exact = 6.0 + 0.35 * 1.6 / 2.0;  // ∫ a sin² over the sinus = a l_s / 2
  EXPECT_NEAR(area, exact, p.h * p.h / 12.0 * 4.0 * 0.35 * std::numbers::pi / 1.6);
  EXPECT_TRUE(has_vertex(mesh, Point(2.0, 1.0)));
}

void expect_refused(const ChannelMeshParams& p, const std::string& parameter) {
  try {
    make_half_channel(p);
    ADD_FAILURE() << "accepted, expected an error naming " << parameter;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(parameter), std::string::npos) << e.what();
  }
}

TEST(GmshChannel, BadRegionsAreRefusedByName) {
  ChannelMeshParams p = refined_channel(1.0 / 8.0, 2.0);
  p.leaflet_region->hinge = Point(2.0, 0.9);
  expect_refused(p, "mesh.leaflet_region.hinge");
  p = refined_channel(1.0 / 8.0, 0.5);
  expect_refused(p, "mesh.leaflet_region.refinement");
  p = refined_channel(1.0 / 8.0, 2.0);
  p.leaflet_region->length = -1.0;
  expect_refused(p, "mesh.leaflet_region.length");
  p = refined_channel(1.0 / 8.0, 2.0);
  p.x_refinement = GradedRegion{1.0, 3.0, 2.0, 0.5};
  expect_refused(p, "mesh.x_refinement");
}

}  // namespace
}  // namespace engine
