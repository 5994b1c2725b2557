#pragma once
// Where an embedded surface cuts the fixed mesh, for the pressure enrichment (issue 10,
// docs/numerics.md "Pressure enrichment"). The surface is described by a level set d, linear on
// each triangle from its vertex values: the signed distance to the leaflet's line (an open
// surface: one straight segment, hinge -> tip) or to a closed polygon (negative inside). A
// triangle is cut when the zero set of d crosses or touches it on the surface; it is then split
// along the zero set into sub-triangles on the side d < 0 (side 0) and d > 0 (side 1).
//
// Side of a vertex: H_a = 1 if d_a > 0 else 0. A vertex on the surface (d_a = 0) belongs to side
// 0: for the leaflet (normal (sin θ, cos θ), pointing downstream) that is the side its vertices
// fall on as soon as the leaflet leaves the 90° stop, so the discrete solution does not jump there
// (with side 1 the moment jumped at the release and the coupling stalled). Vertex distances below
// 1e-9 of the surface's size are set to 0, so a surface lying along mesh edges (the 90° leaflet on
// a structured mesh) gives clean cuts through the vertices.
#include <array>
#include <vector>

#include "engine/mesh/mesh.hpp"

namespace engine {

// The free tip of an open surface (the leaflet ends inside the fluid), chosen by measurement
// (docs/validation.md): under the first two the triangle that holds the tip is not enriched.
//   tip_element: the nodes of that triangle are still enriched by the fully cut triangles they
//                belong to (the jump ends at the tip element's edge).
//   crack:       the nodes of that triangle are not enriched at all (Moës, Dolbow & Belytschko
//                1999: the jump fades to zero over the last cut layer).
//   extended:    the triangle that holds the tip is cut by the line of the segment, as if the
//                leaflet ended at that triangle's edge (the jump reaches its far edge).
enum class TipRule { tip_element, crack, extended };

struct SubTriangle {
  std::array<Point, 3> x;  // counter-clockwise
  int side = 0;            // 0: d <= 0, 1: d >= 0
  double area = 0.0;
  Point centroid = Point::Zero();
};

struct CutElement {
  int triangle = -1;
  std::array<int, 3> vertex_side{};  // H of the triangle's vertices
  std::array<double, 3> level{};     // d at the vertices (after the snap to 0)
  std::vector<SubTriangle> pieces;   // a partition of the triangle (zero-area pieces dropped)
};

struct CutMesh {
  std::vector<CutElement> elements;   // the enriched (cut) triangles
  std::vector<int> end_triangles;     // triangles holding an end of an open surface: not enriched
  std::vector<int> enriched_vertices; // enriched unknown k -> vertex
  std::vector<int> enriched_index;    // vertex -> enriched unknown, or -1 (size: vertices)
  int size() const { return static_cast<int>(enriched_vertices.size()); }
};

// Splits a triangle (counter-clockwise vertices x) by the zero set of the linear function with
// vertex values d into convex pieces fan-triangulated, side 0 first; pieces of area below 1e-14
// of the triangle's are dropped. The pieces partition the triangle.
std::vector<SubTriangle> split_triangle(const std::array<Point, 3>& x, const std::array<double, 3>& d);

// The cut of the mesh by an open segment (surface = {hinge, tip}) or a closed polygon. The
// enriched vertices are the vertices of cut triangles whose enriched function has a support of
// positive area (H differs from the vertex's own side somewhere), minus, under TipRule::crack,
// the vertices of the end triangles. Throws InvalidInput for an open surface that is not one
// segment.
CutMesh cut_mesh(const Mesh& mesh, const std::vector<Point>& surface, bool closed, TipRule rule);

// One flag per triangle: cut by the surface or holding an end of it (cut_mesh's elements and
// end triangles), whatever the tip rule enriches.
std::vector<char> cut_triangle_flags(const Mesh& mesh, const std::vector<Point>& surface, bool closed);

}  // namespace engine
