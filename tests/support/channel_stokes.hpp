#pragma once
// The valve-less paper channel [0, 6] x [0, 1] under steady Stokes flow with p_in = 500 and the
// symmetric viscous form under pure pressure tractions (SPEC §1: Q converges to about 958.3).
#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"

namespace test_support {

struct ChannelStokesResult {
  double flow_rate;      // through the inlet, half channel [cm^2/s]
  double outlet_rate;
  double leakage;        // S(p, p) / (p_in Q)
};

inline ChannelStokesResult channel_stokes_flow_rate(double h) {
  engine::ChannelMeshParams mp;
  mp.h = h;
  const engine::Mesh mesh = engine::make_half_channel(mp);
  engine::FluidParams fluid;
  fluid.convection = false;
  engine::ChannelBoundaryOptions bc;
  bc.inlet_pressure = [](double) { return 500.0; };
  bc.inlet_zero_tangential = false;  // pure pressure traction, as in SPEC §1
  bc.outlet_backflow = false;
  engine::FluidSolver solver(mesh, fluid, engine::channel_boundaries(bc));
  solver.solve_steady({});
  const double q = -solver.flow_rate("inlet");
  return {q, solver.flow_rate("outlet"), solver.energy().pressure_stabilisation / (500.0 * q)};
}

}  // namespace test_support
