#pragma once
// The body-fitted mesh of the paper's half channel with the leaflet as a slit
// (issue 10, part 2): Gmsh (C++ API) triangulates the channel with the leaflet
// segment embedded as an internal curve, with a size field graded towards the
// free tip (the pressure is singular there, p ~ r^(-1/2)), the hinge and the
// two wall corners of the traction boundaries; then every vertex of the leaflet
// except the tip is duplicated, so that the triangles on the downstream face
// use the copies: the leaflet becomes two boundary faces ("leaflet_up",
// "leaflet_down") meeting at the shared tip. The hinge (on the wall) is
// duplicated too, so the pressure may jump across the leaflet there as well.
// Edge midpoints are added for P2 (all boundaries are straight, so they are
// exact).
#include <array>
#include <string>
#include <vector>

#include "engine/mesh/mesh.hpp"

namespace engine::bodyfitted {

// One size h and where it is refined; every length in cm.
struct SlitMeshParams {
  double length = 6.0;  // channel [0, length] x [0, height]
  double height = 1.0;
  bool leaflet = true;          // false: the plain channel (verification without the slit)
  double hinge_x = 2.0;         // hinge C = (hinge_x, height)
  double leaflet_length = 0.8;  // L
  double theta_deg = 90.0;      // tip = C + L (cos θ, -sin θ) (SPEC §1, clockwise from the wall)

  double h = 1.0 / 32;      // size along the leaflet (the ladder halves it)
  double far_factor = 2.0;  // size far from the leaflet: far_factor h (8 left Q
                            // 0.1 % off at h = 1/32)
  double growth = 0.25;     // size grows as h + growth * distance to the leaflet
  // Graded towards the singular points: size = base (r / R)^grading within R of
  // the point, floored where the elements would be as large as their distance
  // to the point (a geometric fan).
  double tip_radius = 0.5;
  double hinge_radius = 0.2;
  double corner_radius = 0.5;  // the inlet/wall and outlet/wall corners (traction meets no-slip)
  double grading = 0.7;        // 1 - mu of the graded mesh; mu = 0.3 here
  int algorithm = 6;           // Gmsh Mesh.Algorithm (6: Frontal-Delaunay)
};

struct SlitEdge {
  std::array<int, 3> n;  // vertex, vertex, midpoint (node ids), domain on the
                         // left of n[0] -> n[1]
  int tag;               // index into SlitMesh::tag_names
  int triangle;          // the triangle it bounds; the edge is its local edge `local`
                         // (nodes local, local+1)
  int local;
};

// P2 mesh: nodes [0, num_vertices) are the triangle vertices (the P1 pressure
// nodes), the others edge midpoints. Triangle nodes: v0, v1, v2
// (counter-clockwise), then the midpoints of (v0, v1), (v1, v2), (v2, v0).
struct SlitMesh {
  std::vector<Point> nodes;
  int num_vertices = 0;
  std::vector<std::array<int, 6>> triangles;
  std::vector<SlitEdge> edges;  // the boundary, both leaflet faces included
  std::vector<std::string> tag_names{"inlet", "outlet", "wall", "axis", "leaflet_up", "leaflet_down"};
  int tip = -1;                        // the shared tip vertex (-1 without a leaflet)
  int hinge_up = -1, hinge_down = -1;  // the hinge vertex and its copy
  Point hinge = Point::Zero(), tip_point = Point::Zero();
  std::vector<int> leaflet_up_vertices,
      leaflet_down_vertices;  // hinge -> tip order, tip in both

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int tag(const std::string& name) const;  // throws InvalidInput
  double area(int t) const;
  // The P1 mesh of the vertices (boundary edges and tags kept), for output and
  // checks.
  Mesh p1() const;
};

// Meshes the channel with Gmsh and cuts the slit. Throws MeshError (Gmsh
// failures, a slit that does not cut cleanly) or InvalidInput (a leaflet that
// does not fit the channel).
SlitMesh make_slit_mesh(const SlitMeshParams& params);

}  // namespace engine::bodyfitted
