#pragma once
// Steady Stokes flow in the paper channel with the leaflet fixed at an angle (SPEC §1):
// constant inlet pressure, the leaflet an embedded rigid segment at rest (u_Σ = 0).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/constrained_solver.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/immersed/pressure_enrichment.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"

namespace test_support {

struct FixedLeafletResult {
  double flow_rate = 0;        // Q through the inlet (half channel)
  double viscous = 0;          // P_visc
  double stabilisation = 0;    // S(p, p), all of it (uncut triangles and both sides of the cut ones)
  double stabilisation_cut_minus = 0, stabilisation_cut_plus = 0;  // its part on the cut triangles
  int enriched = 0;            // enriched pressure unknowns
  // Flow through the leaflet: Q_in minus the flow through the gap between the axis and the tip on
  // the section x = hinge (the multiplier points' normal flux plus the stabilisation flux; for
  // the closed leaflet, θ = 90°, where that section holds the leaflet).
  double leak = 0;
  double leak_through_line = 0;  // of which: int u.n over the leaflet's span of that section (θ = 90°)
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

// int u_x dy over x = x0, y in [0, y1], exact for the P1 field: trapezoids between the crossings
// of the line with the mesh edges (u_x is linear between consecutive crossings).
inline double gap_flow(const engine::Mesh& mesh, const engine::PointLocator& locator, const Eigen::VectorXd& state,
                       double x0, double y1) {
  std::vector<double> ys{0.0, y1};
  for (const auto& tri : mesh.triangles)
    for (int a = 0; a < 3; ++a) {
      const engine::Point& p = mesh.vertices[tri[a]];
      const engine::Point& q = mesh.vertices[tri[(a + 1) % 3]];
      if ((p.x() - x0) * (q.x() - x0) > 0.0 || p.x() == q.x()) {
        if (p.x() == x0) ys.push_back(p.y());
        continue;
      }
      ys.push_back(p.y() + (x0 - p.x()) / (q.x() - p.x()) * (q.y() - p.y()));
    }
  std::sort(ys.begin(), ys.end());
  const auto ux = [&](double y) {
    const auto found = locator.locate(engine::Point(x0, y));
    double u = 0;
    for (int v = 0; v < 3; ++v) u += found->barycentric[v] * state[3 * mesh.triangles[found->triangle][v]];
    return u;
  };
  double q = 0, last = 0.0, u_last = ux(0.0);
  for (double y : ys) {
    if (y <= last || y > y1) continue;
    const double u = ux(y);
    q += 0.5 * (u + u_last) * (y - last);
    last = y;
    u_last = u;
  }
  return q;
}

inline FixedLeafletResult fixed_leaflet_stokes(double h, double theta_deg, double spacing_factor = 1.5,
                                               double p_in = 500.0,
                                               engine::EnrichmentParams enrichment = {engine::PressureJump::none}) {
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
  const PressureEnrichment enriched(solver, leaflet, false, enrichment);
  r.enriched = enriched.size();
  ConstrainedSolver constrained;
  const Eigen::VectorXd u_sigma = Eigen::VectorXd::Zero(2 * k.size());
  const ConstrainedSolution s = constrained.solve(solver, k, u_sigma, Refactorise::always, &enriched);
  const EnergyBudget& e = solver.accept(s.state, solver.time(), s.constraint_power, &s.energy_correction);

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
  r.stabilisation = e.pressure_stabilisation_total();
  r.stabilisation_cut_minus = e.pressure_stabilisation_cut_minus;
  r.stabilisation_cut_plus = e.pressure_stabilisation_cut_plus;
  r.leak = (r.flow_rate - gap_flow(mesh, locator, s.state, hinge.x(), leaflet[1].y())) / r.flow_rate;
  r.leak_through_line = (gap_flow(mesh, locator, s.state, hinge.x(), 1.0) - gap_flow(mesh, locator, s.state, hinge.x(), leaflet[1].y())) / r.flow_rate;
  r.inlet_power = e.boundary("inlet")->traction_power;
  r.constraint_power = e.constraint_power;
  r.residual = e.residual();
  const SurfaceLoad load = surface_load(k, s.multipliers, hinge);
  r.force = load.force;
  r.moment = load.moment;
  return r;
}

}  // namespace test_support
