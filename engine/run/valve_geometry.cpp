#include "engine/run/valve_geometry.hpp"

#include <cmath>
#include <numbers>

#include "engine/common/errors.hpp"
#include "engine/mesh/point_locator.hpp"

namespace engine {

namespace {

std::string text(const Point& x) { return "(" + to_text(x.x()) + ", " + to_text(x.y()) + ")"; }

}  // namespace

void check_leaflet_fits(const RigidLeafletParams& valve, const Mesh& mesh, const std::string& wall_tag) {
  const int wall = mesh.tag(wall_tag);
  double nearest = INFINITY, extent = 0.0;
  for (const auto& e : mesh.boundary_edges) {
    const Point& a = mesh.vertices[e.v[0]];
    const Point& b = mesh.vertices[e.v[1]];
    extent = std::max(extent, (b - a).norm());
    if (e.tag == wall) nearest = std::min(nearest, distance_to_segment(valve.hinge, a, b));
  }
  if (!(nearest <= 1e-9 * std::max(1.0, extent)))
    throw InvalidInput("valve.hinge", text(valve.hinge),
                       "must lie on the '" + wall_tag + "' boundary (distance " + to_text(nearest) + ")");

  // Sample the leaflet over its angle range; every sample must lie inside the mesh.
  const PointLocator locator(mesh);
  const double low = (valve.mode == MotionMode::fixed ? valve.fixed_theta_deg : valve.block_deg);
  const double high = (valve.mode == MotionMode::fixed ? valve.fixed_theta_deg : valve.max_deg);
  for (int k = 0; k <= 32; ++k) {
    const double theta = (low + (high - low) * k / 32.0) * std::numbers::pi / 180.0;
    const Eigen::Vector2d direction(std::cos(theta), -std::sin(theta));
    for (int j = 1; j <= 16; ++j) {
      const Point x = valve.hinge + valve.length * j / 16.0 * direction;
      if (!locator.locate(x))
        throw InvalidInput("valve.length", to_text(valve.length),
                           "the leaflet leaves the channel at θ = " + to_text(theta * 180.0 / std::numbers::pi) +
                               "° (point " + text(x) + " is outside the mesh)");
    }
  }
}

}  // namespace engine
