#include "engine/run/channel_flow.hpp"

namespace engine {

std::vector<BoundarySpec> channel_boundaries(const ChannelBoundaryOptions& options) {
  TractionBoundary outlet;
  if (options.outlet_pressure != 0.0) outlet.pressure = [p = options.outlet_pressure](double) { return p; };
  outlet.backflow_stabilisation = options.outlet_backflow;
  BoundaryCondition inlet;
  if (options.inlet_flow_rate) {
    VelocityBoundary profile;
    profile.velocity = [q = options.inlet_flow_rate, height = options.inlet_height](const Point& x, double t) {
      const double eta = x.y() / height;
      return Vector2(1.5 * q(t) / height * (1.0 - eta * eta), 0.0);
    };
    inlet = profile;
  } else {
    TractionBoundary traction;
    traction.pressure = options.inlet_pressure;
    traction.zero_tangential_velocity = options.inlet_zero_tangential;
    traction.backflow_stabilisation = options.inlet_backflow;
    inlet = traction;
  }
  return {{"inlet", inlet}, {"outlet", outlet}, {"wall", NoSlipBoundary{}}, {"axis", SymmetryBoundary{}}};
}

}  // namespace engine
