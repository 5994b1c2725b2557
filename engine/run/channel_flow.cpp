#include "engine/run/channel_flow.hpp"

namespace engine {

std::vector<BoundarySpec> channel_boundaries(const ChannelBoundaryOptions& options) {
  TractionBoundary inlet;
  inlet.pressure = options.inlet_pressure;
  inlet.zero_tangential_velocity = options.inlet_zero_tangential;
  inlet.backflow_stabilisation = options.inlet_backflow;
  TractionBoundary outlet;
  if (options.outlet_pressure != 0.0) outlet.pressure = [p = options.outlet_pressure](double) { return p; };
  outlet.backflow_stabilisation = options.outlet_backflow;
  return {{"inlet", inlet}, {"outlet", outlet}, {"wall", NoSlipBoundary{}}, {"axis", SymmetryBoundary{}}};
}

}  // namespace engine
