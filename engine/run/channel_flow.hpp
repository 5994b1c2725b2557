#pragma once
// Boundary conditions of the paper's half channel (SPEC §1): traction inlet p_in(t), free
// outlet, no-slip wall, symmetry axis, with the stabilising options of SPEC §2 (2)-(3); or a
// flow-driven inlet: a parabolic velocity profile carrying a prescribed flow rate Q(t).
#include <vector>

#include "engine/fluid/fluid_params.hpp"

namespace engine {

struct ChannelBoundaryOptions {
  TimeFunction inlet_pressure;         // p_in(t) [dyn/cm^2]
  // Q(t) of the half channel [cm^2/s]: when set, the inlet is a velocity inlet
  // u = 3 Q / (2 H) (1 - (y/H)^2) e_x (the plane Poiseuille profile, zero on the wall, symmetric on
  // the axis) instead of the traction; its power enters the budget as the Dirichlet reaction work.
  // The flux of the P1 interpolant of the profile differs from Q by O(h^2) (0.02 % at h = 1/32).
  TimeFunction inlet_flow_rate;
  double inlet_height = 1.0;           // H, the half height at the inlet [cm] (flow-driven inlet)
  bool inlet_zero_tangential = true;   // u_y = 0 on the inlet (SPEC §2 (3): stable)
  bool inlet_backflow = false;         // inflow-directional term at the inlet (total-pressure-like)
  bool outlet_backflow = true;         // outlet backflow stabilisation (SPEC §2 (2))
  double outlet_pressure = 0.0;        // sigma n = -p_out n on the outlet
};

// Conditions for the tags "inlet", "outlet", "wall", "axis" of make_half_channel.
std::vector<BoundarySpec> channel_boundaries(const ChannelBoundaryOptions& options);

}  // namespace engine
