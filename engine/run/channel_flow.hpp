#pragma once
// Boundary conditions of the paper's half channel (SPEC §1): traction inlet p_in(t), free
// outlet, no-slip wall, symmetry axis, with the stabilising options of SPEC §2 (2)-(3).
#include <vector>

#include "engine/fluid/fluid_params.hpp"

namespace engine {

struct ChannelBoundaryOptions {
  TimeFunction inlet_pressure;         // p_in(t) [dyn/cm^2]
  bool inlet_zero_tangential = true;   // u_y = 0 on the inlet (SPEC §2 (3): stable)
  bool inlet_backflow = false;         // inflow-directional term at the inlet (total-pressure-like)
  bool outlet_backflow = true;         // outlet backflow stabilisation (SPEC §2 (2))
  double outlet_pressure = 0.0;        // sigma n = -p_out n on the outlet
};

// Conditions for the tags "inlet", "outlet", "wall", "axis" of make_half_channel.
std::vector<BoundarySpec> channel_boundaries(const ChannelBoundaryOptions& options);

}  // namespace engine
