#pragma once
// Checks that a rigid leaflet fits its channel before a run: the hinge lies on the wall and the
// leaflet stays inside the fluid mesh over its whole range of angles [θ_block, θ_max].
#include <string>

#include "engine/mesh/mesh.hpp"
#include "engine/structure/rigid_leaflet.hpp"

namespace engine {

// Throws InvalidInput naming valve.hinge (not on the boundary tagged `wall_tag`) or
// valve.length (the leaflet leaves the mesh at some angle, e.g. crosses the axis).
void check_leaflet_fits(const RigidLeafletParams& valve, const Mesh& mesh, const std::string& wall_tag = "wall");

}  // namespace engine
