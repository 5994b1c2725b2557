#pragma once
// Triangular mesh with tagged boundary edges: the fixed mesh of the fluid (SPEC §2).
#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace engine {

using Point = Eigen::Vector2d;

// A boundary edge, oriented so that the domain lies on its left (counter-clockwise around the
// domain): the outward unit normal is (dy, -dx)/|d| with d = x[v[1]] - x[v[0]].
struct BoundaryEdge {
  std::array<int, 2> v;
  int tag;  // index into Mesh::tag_names
};

struct Mesh {
  std::vector<Point> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise (positive area)
  std::vector<BoundaryEdge> boundary_edges;
  std::vector<std::string> tag_names;  // boundary tag id -> name ("inlet", "wall", ...)

  int num_vertices() const { return static_cast<int>(vertices.size()); }
  int num_triangles() const { return static_cast<int>(triangles.size()); }

  // Tag id of a named boundary; throws InvalidInput naming the tag and the tags present.
  int tag(std::string_view name) const;
  bool has_tag(std::string_view name) const;

  // Signed area of triangle t (positive when counter-clockwise).
  double area(int t) const;
  // Diameter of triangle t (longest edge): the element size h_K of the stabilisation.
  double diameter(int t) const;
  // The cell size of triangle t: sqrt(2 |K|), the spacing h of a structured mesh's half-quads
  // (sqrt(dx dy) for graded ones), about 0.93 times the side of an equilateral triangle. What
  // samplers use to resolve the mesh (sections, probes), whatever mesher made it.
  double cell_size(int t) const;
  // The shortest boundary edge of the tag [cm] (the resolution along that boundary).
  double smallest_edge(int tag) const;
  // Vertices that lie on a boundary edge of the given tag, sorted and unique.
  std::vector<int> boundary_vertices(int tag) const;
};

// Distance from x to the segment [a, b] (a != b).
double distance_to_segment(const Point& x, const Point& a, const Point& b);

// Checks the invariants above (indices in range, positive areas, boundary edges are edges of a
// triangle with the domain on their left, every edge on the hull is tagged, tags in range).
// Throws MeshError naming the first violation.
void validate(const Mesh& mesh);

}  // namespace engine
