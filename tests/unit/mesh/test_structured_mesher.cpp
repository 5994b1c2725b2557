// Structured meshes of the half channel and the rectangle, graded node spacing, and the Mesh
// queries and invariant checks (validate) they rely on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "engine/common/errors.hpp"
#include "engine/mesh/mesh.hpp"
#include "engine/mesh/structured_mesher.hpp"

namespace engine {
namespace {

double total_area(const Mesh& mesh) {
  double area = 0.0;
  for (int t = 0; t < mesh.num_triangles(); ++t) area += mesh.area(t);
  return area;
}

double boundary_length(const Mesh& mesh, const std::string& name) {
  const int tag = mesh.tag(name);
  double length = 0.0;
  for (const auto& edge : mesh.boundary_edges) {
    if (edge.tag == tag) length += (mesh.vertices[edge.v[1]] - mesh.vertices[edge.v[0]]).norm();
  }
  return length;
}

// Exact area below the polygonal wall: trapezoids under each wall edge (they run right to left).
double area_below_wall(const Mesh& mesh) {
  double area = 0.0;
  for (const auto& edge : mesh.boundary_edges) {
    if (edge.tag != mesh.tag("wall")) continue;
    const Point& from = mesh.vertices[edge.v[0]];
    const Point& to = mesh.vertices[edge.v[1]];
    area += 0.5 * (from.x() - to.x()) * (from.y() + to.y());
  }
  return area;
}

// Expects `action` to throw InvalidInput naming `parameter`.
template <typename Action>
void expect_invalid(Action action, const std::string& parameter) {
  try {
    action();
    ADD_FAILURE() << "no InvalidInput for " << parameter;
  } catch (const InvalidInput& error) {
    EXPECT_EQ(error.parameter(), parameter) << error.what();
    EXPECT_NE(std::string(error.what()).find(parameter), std::string::npos) << error.what();
  }
}

// Expects `mesh` to fail validation with a message containing `fragment`.
void expect_invalid_mesh(const Mesh& mesh, const std::string& fragment) {
  try {
    validate(mesh);
    ADD_FAILURE() << "validate accepted a mesh that should contain: " << fragment;
  } catch (const MeshError& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

std::vector<double> spacings_within(const std::vector<double>& nodes, double begin, double end) {
  std::vector<double> spacings;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    if (nodes[k] >= begin && nodes[k + 1] <= end) spacings.push_back(nodes[k + 1] - nodes[k]);
  }
  return spacings;
}

// Spacing relative to the target, within 10%: the grading only approximates h(x) locally.
void expect_spacing_near(const std::vector<double>& spacings, double target) {
  ASSERT_FALSE(spacings.empty());
  for (double spacing : spacings) EXPECT_NEAR(spacing / target, 1.0, 0.1);
}

TEST(GradedNodes, UniformNodesHaveExactEndpointsAndEqualSpacing) {
  const std::vector<double> nodes = graded_nodes(0.3, 2.1, 0.1, std::nullopt);
  ASSERT_EQ(nodes.size(), 19u);
  // The endpoints are set, not computed: exact.
  EXPECT_EQ(nodes.front(), 0.3);
  EXPECT_EQ(nodes.back(), 2.1);
  // Constant density: every spacing is 1.8/18 up to rounding of a few ulps.
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
    EXPECT_NEAR(nodes[k + 1] - nodes[k], 0.1, 1e-12);
}

TEST(GradedNodes, RefinedRegionIsFinerAndTheRestKeepsH) {
  const GradedRegion region{.begin = 2.0, .end = 3.0, .refinement = 4.0, .transition = 0.5};
  const std::vector<double> nodes = graded_nodes(0.0, 6.0, 0.1, region);
  // Integral of the density: 4/0.1 outside + 1*40 inside + 2 bands of 0.5*(10+40)/2 = 105.
  ASSERT_EQ(nodes.size(), 106u);
  EXPECT_EQ(nodes.front(), 0.0);
  EXPECT_EQ(nodes.back(), 6.0);
  EXPECT_TRUE(std::is_sorted(nodes.begin(), nodes.end(), std::less_equal<>()));
  expect_spacing_near(spacings_within(nodes, 2.0, 3.0), 0.025);
  expect_spacing_near(spacings_within(nodes, 0.0, 1.5), 0.1);
  expect_spacing_near(spacings_within(nodes, 3.5, 6.0), 0.1);
}

TEST(GradedNodes, RegionReachingPastTheIntervalIsClipped) {
  const GradedRegion region{.begin = 0.8, .end = 5.0, .refinement = 2.0, .transition = 0.1};
  const std::vector<double> nodes = graded_nodes(0.0, 1.0, 0.05, region);
  EXPECT_EQ(nodes.front(), 0.0);
  EXPECT_EQ(nodes.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(nodes.begin(), nodes.end(), std::less_equal<>()));
  expect_spacing_near(spacings_within(nodes, 0.8, 1.0), 0.025);
  expect_spacing_near(spacings_within(nodes, 0.0, 0.7), 0.05);
}

TEST(GradedNodes, RejectsInvalidParameters) {
  expect_invalid([] { graded_nodes(0.0, 1.0, 0.0, std::nullopt); }, "mesh.h");
  expect_invalid([] { graded_nodes(0.0, 1.0, -0.1, std::nullopt); }, "mesh.h");
  expect_invalid([] { graded_nodes(1.0, 1.0, 0.1, std::nullopt); }, "graded_nodes.b");
  expect_invalid([] { graded_nodes(0.0, 1.0, 0.1, GradedRegion{.refinement = 0.5}); },
                 "graded_region.refinement");
  expect_invalid([] { graded_nodes(0.0, 1.0, 0.1, GradedRegion{.transition = 0.0}); },
                 "graded_region.transition");
  expect_invalid([] { graded_nodes(0.0, 1.0, 0.1, GradedRegion{.begin = 0.6, .end = 0.4}); },
                 "graded_region.end");
}

RectangleMeshParams rectangle(double x0, double x1, double y0, double y1, double h,
                              DiagonalPattern pattern = DiagonalPattern::alternating) {
  RectangleMeshParams params;
  params.x0 = x0;
  params.x1 = x1;
  params.y0 = y0;
  params.y1 = y1;
  params.h = h;
  params.pattern = pattern;
  return params;
}

ChannelMeshParams eighth_channel() {
  ChannelMeshParams params;
  params.length = 6.0;
  params.height = 1.0;
  params.h = 1.0 / 8.0;
  return params;
}

TEST(HalfChannelMesh, EighthSpacingHas768TrianglesAnd441Vertices) {
  const Mesh mesh = make_half_channel(eighth_channel());
  EXPECT_EQ(mesh.num_triangles(), 2 * 48 * 8);
  EXPECT_EQ(mesh.num_vertices(), 49 * 9);
  EXPECT_EQ(mesh.boundary_edges.size(), 2u * (48 + 8));
  EXPECT_EQ(mesh.tag_names, (std::vector<std::string>{"inlet", "outlet", "wall", "axis"}));
  EXPECT_EQ(mesh.tag("inlet"), 0);
  EXPECT_EQ(mesh.tag("outlet"), 1);
  EXPECT_EQ(mesh.tag("wall"), 2);
  EXPECT_EQ(mesh.tag("axis"), 3);
  EXPECT_NO_THROW(validate(mesh));
}

TEST(HalfChannelMesh, AreaAndBoundaryLengthsAreExact) {
  const Mesh mesh = make_half_channel(eighth_channel());
  // Sums of a few hundred exactly representable products: exact to rounding.
  EXPECT_NEAR(total_area(mesh), 6.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "inlet"), 1.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "outlet"), 1.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "wall"), 6.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "axis"), 6.0, 1e-12);
}

TEST(HalfChannelMesh, BoundaryEdgesLieOnTheirSides) {
  const Mesh mesh = make_half_channel(eighth_channel());
  for (const auto& edge : mesh.boundary_edges) {
    const Point& from = mesh.vertices[edge.v[0]];
    const Point& to = mesh.vertices[edge.v[1]];
    // Coordinates are set from the node lists: the sides are exactly x = 0, x = 6, y = 0, y = 1.
    switch (edge.tag) {
      case 0:
        EXPECT_TRUE(from.x() == 0.0 && to.x() == 0.0 && from.y() > to.y());
        break;
      case 1:
        EXPECT_TRUE(from.x() == 6.0 && to.x() == 6.0 && from.y() < to.y());
        break;
      case 2:
        EXPECT_TRUE(from.y() == 1.0 && to.y() == 1.0 && from.x() > to.x());
        break;
      case 3:
        EXPECT_TRUE(from.y() == 0.0 && to.y() == 0.0 && from.x() < to.x());
        break;
      default:
        ADD_FAILURE() << "unexpected tag " << edge.tag;
    }
  }
}

// Counts the triangle sides that are falling diagonals (dx * dy < 0) of a structured mesh.
int falling_diagonals(const Mesh& mesh) {
  int count = 0;
  for (const auto& triangle : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Point d = mesh.vertices[triangle[(k + 1) % 3]] - mesh.vertices[triangle[k]];
      if (d.x() * d.y() < 0.0) ++count;
    }
  }
  return count;
}

TEST(HalfChannelMesh, DiagonalPatterns) {
  ChannelMeshParams params = eighth_channel();
  params.pattern = DiagonalPattern::right;
  EXPECT_EQ(falling_diagonals(make_half_channel(params)), 0);
  params.pattern = DiagonalPattern::alternating;
  // Half of the 384 quads are split along the falling diagonal, shared by their two triangles.
  EXPECT_EQ(falling_diagonals(make_half_channel(params)), 2 * 192);
}

TEST(HalfChannelMesh, EveryTriangleIsCounterClockwise) {
  ChannelMeshParams params = eighth_channel();
  params.wall_profile = sinus_wall();
  const Mesh mesh = make_half_channel(params);
  for (int t = 0; t < mesh.num_triangles(); ++t) EXPECT_GT(mesh.area(t), 0.0) << "triangle " << t;
}

TEST(HalfChannelMesh, SinusChannelAreaIsThePolygonAreaUnderTheWallNodes) {
  ChannelMeshParams params = eighth_channel();
  params.h = 1.0 / 16.0;
  const auto wall = sinus_wall(2.0, 1.6, 0.35);
  params.wall_profile = wall;
  const Mesh mesh = make_half_channel(params);
  EXPECT_NO_THROW(validate(mesh));
  // The mesh is exactly the polygon under the wall nodes: equal up to the rounding of sums.
  EXPECT_NEAR(total_area(mesh), area_below_wall(mesh), 1e-12);
  for (int v : mesh.boundary_vertices(mesh.tag("wall"))) {
    // eta = 1 at the wall, so y is the profile value itself: exact.
    EXPECT_EQ(mesh.vertices[v].y(), wall(mesh.vertices[v].x()));
  }
  EXPECT_NEAR(boundary_length(mesh, "inlet"), 1.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "outlet"), 1.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "axis"), 6.0, 1e-12);
  // H_ref is the sinus height 1.35: no cell is taller than h (1e-12 for the rounding of y).
  for (const auto& triangle : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Point side = mesh.vertices[triangle[(k + 1) % 3]] - mesh.vertices[triangle[k]];
      if (side.x() == 0.0) {
        EXPECT_LE(std::abs(side.y()), params.h + 1e-12);
      }
    }
  }
}

TEST(HalfChannelMesh, GradedChannelIsValidAndRefined) {
  ChannelMeshParams params = eighth_channel();
  params.h = 1.0 / 16.0;
  params.x_refinement =
      GradedRegion{.begin = 2.0, .end = 4.0, .refinement = 3.0, .transition = 0.5};
  params.y_refinement =
      GradedRegion{.begin = 0.0, .end = 0.3, .refinement = 2.0, .transition = 0.2};
  params.wall_profile = sinus_wall();
  const Mesh mesh = make_half_channel(params);
  EXPECT_NO_THROW(validate(mesh));
  EXPECT_NEAR(total_area(mesh), area_below_wall(mesh), 1e-12);  // exact polygon area, as above
  std::vector<double> axis_x;
  for (int v : mesh.boundary_vertices(mesh.tag("axis"))) axis_x.push_back(mesh.vertices[v].x());
  std::sort(axis_x.begin(), axis_x.end());
  expect_spacing_near(spacings_within(axis_x, 2.0, 4.0), params.h / 3.0);
  expect_spacing_near(spacings_within(axis_x, 0.0, 1.5), params.h);
}

TEST(HalfChannelMesh, RejectsInvalidParameters) {
  const auto with = [](auto change) {
    return [change] {
      ChannelMeshParams params = eighth_channel();
      change(params);
      make_half_channel(params);
    };
  };
  expect_invalid(with([](ChannelMeshParams& p) { p.h = 0.0; }), "mesh.h");
  expect_invalid(with([](ChannelMeshParams& p) { p.h = -1.0; }), "mesh.h");
  expect_invalid(with([](ChannelMeshParams& p) { p.h = 2.0; }), "mesh.h");
  expect_invalid(with([](ChannelMeshParams& p) { p.length = 0.0; }), "mesh.length");
  expect_invalid(with([](ChannelMeshParams& p) { p.length = -6.0; }), "mesh.length");
  expect_invalid(with([](ChannelMeshParams& p) { p.height = 0.0; }), "mesh.height");
  expect_invalid(
      with([](ChannelMeshParams& p) { p.wall_profile = [](double x) { return 1.0 - x / 3.0; }; }),
      "mesh.wall_profile");
  expect_invalid(
      with([](ChannelMeshParams& p) { p.x_refinement = GradedRegion{.refinement = 0.0}; }),
      "mesh.x_refinement.refinement");
  expect_invalid(
      with([](ChannelMeshParams& p) { p.y_refinement = GradedRegion{.transition = -1.0}; }),
      "mesh.y_refinement.transition");
}

TEST(HalfChannelMesh, SinusWallProfile) {
  const auto wall = sinus_wall(2.0, 1.6, 0.35);
  // sin^2 at 0, pi/2 and pi: exact up to the rounding of sin(pi) ~ 1e-16.
  EXPECT_EQ(wall(1.0), 1.0);
  EXPECT_NEAR(wall(2.0), 1.0, 1e-15);
  EXPECT_NEAR(wall(2.8), 1.35, 1e-15);
  EXPECT_NEAR(wall(3.6), 1.0, 1e-15);
  EXPECT_EQ(wall(5.0), 1.0);
  expect_invalid([] { sinus_wall(2.0, 0.0, 0.35); }, "sinus_wall.l_s");
  expect_invalid([] { sinus_wall(2.0, 1.6, -1.0); }, "sinus_wall.a");
}

TEST(RectangleMesh, AreaTagsAndBoundaryLengths) {
  const Mesh mesh = make_rectangle(rectangle(-1.0, 2.0, 0.5, 1.5, 0.1));
  EXPECT_EQ(mesh.num_triangles(), 2 * 30 * 10);
  EXPECT_EQ(mesh.num_vertices(), 31 * 11);
  EXPECT_EQ(mesh.tag_names, (std::vector<std::string>{"left", "right", "bottom", "top"}));
  EXPECT_NO_THROW(validate(mesh));
  // Sums of a few hundred rounded products: 1e-12.
  EXPECT_NEAR(total_area(mesh), 3.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "left"), 1.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "right"), 1.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "bottom"), 3.0, 1e-12);
  EXPECT_NEAR(boundary_length(mesh, "top"), 3.0, 1e-12);
  for (int t = 0; t < mesh.num_triangles(); ++t) EXPECT_GT(mesh.area(t), 0.0);
}

TEST(RectangleMesh, GradedRectangleIsValid) {
  RectangleMeshParams params = rectangle(0.0, 1.0, 0.0, 1.0, 0.05, DiagonalPattern::right);
  params.x_refinement =
      GradedRegion{.begin = 0.4, .end = 0.6, .refinement = 4.0, .transition = 0.1};
  params.y_refinement =
      GradedRegion{.begin = 0.0, .end = 0.1, .refinement = 2.0, .transition = 0.1};
  const Mesh mesh = make_rectangle(params);
  EXPECT_NO_THROW(validate(mesh));
  EXPECT_NEAR(total_area(mesh), 1.0, 1e-12);  // exact up to the rounding of the sum
  for (int t = 0; t < mesh.num_triangles(); ++t) EXPECT_GT(mesh.area(t), 0.0);
}

TEST(RectangleMesh, RejectsInvalidParameters) {
  expect_invalid([] { make_rectangle(rectangle(1.0, 1.0, 0.0, 1.0, 0.1)); }, "mesh.x1");
  expect_invalid([] { make_rectangle(rectangle(0.0, 1.0, 2.0, 1.0, 0.1)); }, "mesh.y1");
  expect_invalid([] { make_rectangle(rectangle(0.0, 1.0, 0.0, 1.0, 0.0)); }, "mesh.h");
  expect_invalid([] { make_rectangle(rectangle(0.0, 1.0, 0.0, 1.0, 1.5)); }, "mesh.h");
}

TEST(MeshQueries, TagsBoundaryVerticesAndDiameter) {
  const Mesh mesh = make_half_channel(eighth_channel());
  EXPECT_TRUE(mesh.has_tag("wall"));
  EXPECT_FALSE(mesh.has_tag("leaflet"));
  try {
    mesh.tag("leaflet");
    ADD_FAILURE() << "no exception for an unknown tag";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(error.parameter(), "boundary tag");
    const std::string message = error.what();
    EXPECT_NE(message.find("leaflet"), std::string::npos) << message;
    EXPECT_NE(message.find("inlet, outlet, wall, axis"), std::string::npos) << message;
  }
  const std::vector<int> inlet = mesh.boundary_vertices(mesh.tag("inlet"));
  ASSERT_EQ(inlet.size(), 9u);
  EXPECT_TRUE(std::is_sorted(inlet.begin(), inlet.end(), std::less_equal<>()));  // sorted, unique
  for (int v : inlet) EXPECT_EQ(mesh.vertices[v].x(), 0.0);
  // Right isosceles triangles of side 1/8: the longest side is the diagonal (rounding only).
  for (int t = 0; t < mesh.num_triangles(); ++t)
    EXPECT_NEAR(mesh.diameter(t), std::sqrt(2.0) / 8.0, 1e-15);
}

Mesh small_square() {
  return make_rectangle(rectangle(0.0, 1.0, 0.0, 1.0, 0.5, DiagonalPattern::right));
}

TEST(MeshValidate, RejectsBrokenMeshes) {
  Mesh clockwise = small_square();
  std::swap(clockwise.triangles[3][1], clockwise.triangles[3][2]);
  expect_invalid_mesh(clockwise, "triangle 3");

  Mesh out_of_range = small_square();
  out_of_range.triangles[1][0] = 42;
  expect_invalid_mesh(out_of_range, "refers to vertex 42");

  Mesh reversed = small_square();
  std::swap(reversed.boundary_edges[2].v[0], reversed.boundary_edges[2].v[1]);
  expect_invalid_mesh(reversed, "domain on its right");

  Mesh untagged = small_square();
  untagged.boundary_edges.pop_back();
  expect_invalid_mesh(untagged, "untagged boundary edge");

  Mesh bad_tag = small_square();
  bad_tag.boundary_edges[0].tag = 4;
  expect_invalid_mesh(bad_tag, "has tag 4");

  Mesh interior = small_square();
  interior.boundary_edges.push_back({{interior.triangles[0][0], interior.triangles[0][2]}, 0});
  expect_invalid_mesh(interior, "two triangles");

  Mesh repeated = small_square();
  repeated.boundary_edges.push_back(repeated.boundary_edges.front());
  expect_invalid_mesh(repeated, "listed twice");
}

}  // namespace
}  // namespace engine
