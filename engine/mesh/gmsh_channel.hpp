#pragma once
// The half channel meshed by Gmsh, refined where the leaflet lives (issue 10, part 3): the
// region of LeafletRegion gets cells of h / refinement and the rest cells of about h, at a
// fraction of the vertices a uniformly refined mesh would need.
#include "engine/mesh/structured_mesher.hpp"

namespace engine {

// Distance from p to the quarter disc the leaflet sweeps (0 inside) [cm].
double distance_to_sweep(const Point& p, const LeafletRegion& region);

// The cell size asked of Gmsh at p: h / refinement within the margin of the sweep, then growing
// by `growth` per unit distance up to h.
double leaflet_region_size(const Point& p, double h, const LeafletRegion& region);

// Requires params.leaflet_region (make_half_channel calls it then). Tags as the structured
// channel: "inlet" (x = 0), "outlet" (x = length), "wall" (top), "axis" (y = 0). The hinge is a
// mesh vertex. A wall profile is meshed as a spline through the profile sampled every h / 2
// upstream and downstream of the hinge, and the wall nodes then moved onto the profile (by less
// than 1e-4 here): the wall is the profile's interpolant, as in the structured channel. Throws InvalidInput naming the parameter, MeshError when Gmsh
// fails.
Mesh make_gmsh_channel(const ChannelMeshParams& params);

}  // namespace engine
