#pragma once
// Steady Stokes flow in the paper channel with the leaflet fixed at an angle (SPEC §1):
// constant inlet pressure, the leaflet an embedded rigid segment at rest (u_Σ = 0).
#include <cmath>
#include <numbers>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/constrained_solver.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"

namespace test_support {

struct FixedLeafletResult {
  double flow_rate = 0;        // Q through the inlet (half channel)
  double viscous = 0;          // P_visc
  double stabilisation = 0;    // S(p, p)
  double inlet_power = 0;      // p_in Q (the traction work)
  double constraint_power = 0; // λ . K~U (zero for a fixed leaflet)
  double residual = 0;         // P_num
  engine::Vector2 force = engine::Vector2::Zero();
  double moment = 0;
  double max_kinematic_error = 0;  // max_i |u(x_i) - u_Σ(x_i)|
  double max_velocity = 0;
  int points = 0;
  double conditioning = 0;
};

inline FixedLeafletResult fixed_leaflet_stokes(double h, double theta_deg, double spacing_factor = 1.5,
                                               double p_in = 500.0) {
  using namespace engine;
  ChannelMeshParams mp;
  mp.h = h;
  const Mesh mesh = make_half_channel(mp);
  const PointLocator locator(mesh);
  FluidParams fluid;
  fluid.convection = false;
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = [p_in](double) { return p_in; };
  FluidSolver solver(mesh, fluid, channel_boundaries(bc));

  const Point hinge(2.0, 1.0);
  const double theta = theta_deg * std::numbers::pi / 180.0;
  const std::vector<Point> leaflet{hinge, hinge + 0.8 * Point(std::cos(theta), -std::sin(theta))};
  const SurfaceSampling sampling = sample_surface(leaflet, false, mesh, locator, spacing_factor);
  const SurfaceInterpolation k = interpolate_at(place_points(leaflet, sampling), mesh, locator);
  FixedLeafletResult r;
  r.conditioning = check_multiplier_conditioning(k, solver.is_dirichlet());
  r.points = k.size();

  solver.assemble_steady();
  ConstrainedSolver constrained;
  const Eigen::VectorXd u_sigma = Eigen::VectorXd::Zero(2 * k.size());
  const ConstrainedSolution s = constrained.solve(solver, k, u_sigma, true);
  const EnergyBudget& e = solver.accept(s.state, solver.time(), s.constraint_power);

  for (int i = 0; i < k.size(); ++i) {
    Vector2 u = Vector2::Zero();
    for (int v = 0; v < 3; ++v)
      u += k.weights[i][v] * Vector2(s.state[3 * k.vertices[i][v]], s.state[3 * k.vertices[i][v] + 1]);
    r.max_kinematic_error = std::max(r.max_kinematic_error, u.norm());
  }
  for (int v = 0; v < mesh.num_vertices(); ++v)
    r.max_velocity = std::max(r.max_velocity, std::hypot(s.state[3 * v], s.state[3 * v + 1]));
  r.flow_rate = -e.boundary("inlet")->flow_rate;
  r.viscous = e.viscous_dissipation;
  r.stabilisation = e.pressure_stabilisation;
  r.inlet_power = e.boundary("inlet")->traction_power;
  r.constraint_power = e.constraint_power;
  r.residual = e.residual();
  const SurfaceLoad load = surface_load(k, s.multipliers, hinge);
  r.force = load.force;
  r.moment = load.moment;
  return r;
}

}  // namespace test_support
