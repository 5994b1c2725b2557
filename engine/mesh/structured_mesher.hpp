#pragma once
// Triangulations of the half channel and of a plain rectangle (SPEC §1, §5): structured, or for
// a channel refined where its leaflet lives, unstructured by Gmsh (engine/mesh/gmsh_channel.cpp).
#include <functional>
#include <optional>

#include "engine/mesh/mesh.hpp"

namespace engine {

// Local refinement along one axis: the spacing is h/refinement inside [begin, end] and blends
// smoothly (linearly in the local density over `transition` on each side) back to h outside.
struct GradedRegion {
  double begin = 0.0;
  double end = 0.0;
  double refinement = 1.0;  // >= 1
  double transition = 0.5;  // > 0, length of the blend on each side
};

// The region a leaflet hinged on the top wall sweeps as it opens downstream (θ in [0°, 90°], tip
// at hinge + length (cos θ, −sin θ)): the quarter disc of radius `length` below and downstream of
// the hinge, widened by `margin` on every side (the closed leaflet's upstream face, the gap under
// its tip, the tip at every angle). Cells of h / refinement there, growing back to h at `growth`
// (cell size per unit distance) outside.
struct LeafletRegion {
  Point hinge{0.0, 0.0};
  double length = 0.0;      // > 0 [cm]
  double margin = 0.1;      // >= 0 [cm]
  double refinement = 1.0;  // >= 1
  double growth = 0.2;      // > 0
};

// How each structured quad is split into two triangles.
enum class DiagonalPattern {
  alternating,  // diagonals alternate direction like a chequerboard (no preferred direction)
  right,        // every diagonal from lower-left to upper-right
};

// Half channel [0, length] x [0, y_wall(x)], tags "inlet" (x = 0), "outlet" (x = length),
// "wall" (top), "axis" (y = 0). Cells of size about h; the y coordinates are scaled by the wall
// profile, so node j of column i sits at y = eta_j * y_wall(x_i) (eta uniform or graded on [0, 1]).
struct ChannelMeshParams {
  double length = 6.0;
  double height = 1.0;  // used when wall_profile is empty
  double h = 1.0 / 32.0;
  std::optional<GradedRegion> x_refinement;  // e.g. the valve and the jet downstream
  std::optional<GradedRegion> y_refinement;  // in units of the local channel height, within [0, 1]
  std::function<double(double)> wall_profile;  // y_wall(x) > 0; empty: flat wall at `height`
  DiagonalPattern pattern = DiagonalPattern::alternating;
  // Set: an unstructured Gmsh mesh of size h refined in the leaflet's region (x_refinement,
  // y_refinement and pattern then do not apply and must be left unset).
  std::optional<LeafletRegion> leaflet_region;
};
Mesh make_half_channel(const ChannelMeshParams& params);

// Rectangle [x0, x1] x [y0, y1], tags "left", "right", "bottom", "top".
struct RectangleMeshParams {
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  double h = 0.1;
  std::optional<GradedRegion> x_refinement;
  std::optional<GradedRegion> y_refinement;  // in y units
  DiagonalPattern pattern = DiagonalPattern::alternating;
};
Mesh make_rectangle(const RectangleMeshParams& params);

// Aortic-sinus wall of the paper's Test 2 (SPEC §5): 1 + a sin^2(pi (x - x_s)/l_s) on
// [x_s, x_s + l_s], 1 elsewhere.
std::function<double(double)> sinus_wall(double x_s = 2.0, double l_s = 1.6, double a = 0.35);

// 1D node positions on [a, b] with nominal spacing h and optional graded region; the first node
// is a and the last b exactly. Exposed for tests.
std::vector<double> graded_nodes(double a, double b, double h, const std::optional<GradedRegion>& region);

}  // namespace engine
