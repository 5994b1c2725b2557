#include "study/case_setup.hpp"

#include <cmath>
#include <numbers>

#include "engine/common/errors.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/valve_geometry.hpp"

namespace study {

namespace {

// θ(t) piecewise linear through the table, periodic with the table's last time.
engine::TimeFunction periodic_table(std::vector<double> times, std::vector<double> values) {
  return [times = std::move(times), values = std::move(values)](double t) {
    const double period = times.back();
    const double tau = t - period * std::floor(t / period);
    std::size_t k = 1;
    while (k + 1 < times.size() && times[k] < tau) ++k;
    const double s = (tau - times[k - 1]) / (times[k] - times[k - 1]);
    return values[k - 1] + s * (values[k] - values[k - 1]);
  };
}

}  // namespace

engine::TimeFunction inlet_pressure(const InletConfig& inlet) {
  if (inlet.kind == InletKind::constant) return [p = inlet.pressure](double) { return p; };
  engine::PaperPulse pulse;
  pulse.p0 = inlet.p0;
  pulse.t1 = inlet.t1;
  pulse.t2 = inlet.t2;
  pulse.t3 = inlet.t3;
  pulse.t4 = inlet.t4;
  pulse.validate();
  return pulse;
}

double inlet_period(const CaseConfig& config) {
  return config.inlet.kind == InletKind::paper_pulse ? config.inlet.t4 : config.time.t_end;
}

engine::Mesh build_mesh(const CaseConfig& config) {
  engine::ChannelMeshParams params;
  params.length = config.geometry.length;
  params.height = config.geometry.height;
  params.h = config.mesh.h;
  if (config.mesh.refinement > 1.0)
    params.x_refinement = engine::GradedRegion{config.mesh.refine_begin, config.mesh.refine_end,
                                               config.mesh.refinement, 0.5};
  if (config.geometry.sinus) {
    const GeometryConfig& g = config.geometry;
    const auto bulge = engine::sinus_wall(g.sinus_start, g.sinus_length, g.sinus_amplitude);
    params.wall_profile = [bulge, height = g.height](double x) { return height * bulge(x); };
  }
  return engine::make_half_channel(params);
}

engine::RigidLeafletParams leaflet_params(const CaseConfig& config) {
  const ValveConfig& v = config.valve;
  engine::RigidLeafletParams p;
  p.hinge = engine::Point(v.hinge_x, v.hinge_y);
  p.length = v.length;
  p.inertia = v.inertia;
  p.block_deg = v.block_deg;
  p.max_deg = v.max_deg;
  p.theta0_deg = v.theta0_deg;
  p.initial_time = 0.0;
  switch (v.mode) {
    case ValveMode::free: p.mode = engine::MotionMode::free; break;
    case ValveMode::fixed:
      p.mode = engine::MotionMode::fixed;
      p.fixed_theta_deg = v.fixed_deg;
      break;
    case ValveMode::prescribed:
      p.mode = engine::MotionMode::prescribed;
      p.prescribed_theta_deg = periodic_table(v.prescribed_times, v.prescribed_deg);
      break;
    case ValveMode::none: throw engine::InvalidInput("valve.mode", "none", "a case without valve has no leaflet");
  }
  return p;
}

engine::FsiParams fsi_params(const CaseConfig& config) {
  engine::FsiParams p;
  const CouplingConfig& c = config.coupling;
  p.scheme = c.scheme == CouplingSchemeKind::implicit ? engine::CouplingScheme::implicit
                                                      : engine::CouplingScheme::geometry_explicit;
  p.coupling.relative_tolerance = c.tolerance;
  p.coupling.absolute_tolerance = c.absolute_tolerance;
  p.coupling.max_iterations = c.max_iterations;
  p.coupling.acceleration = c.acceleration == AccelerationKind::aitken
                                ? engine::CouplingParams::Acceleration::aitken
                                : engine::CouplingParams::Acceleration::constant;
  p.coupling.constant_relaxation = c.relaxation;
  p.coupling.aitken.initial_relaxation = c.relaxation;
  p.moment_centre = engine::Point(config.valve.hinge_x, config.valve.hinge_y);
  return p;
}

CaseModel::CaseModel(const CaseConfig& c) : config(c), mesh(build_mesh(c)), inlet(inlet_pressure(c.inlet)) {
  engine::FluidParams fp;
  fp.rho = c.fluid.rho;
  fp.eta = c.fluid.eta;
  fp.convection = c.fluid.convection;
  fp.supg = c.fluid.supg;
  fp.pressure_stabilisation = c.fluid.pressure_stabilisation;
  fp.linear_solver.refactorisation_interval = c.fluid.refactorisation_interval;
  engine::ChannelBoundaryOptions bc;
  bc.inlet_pressure = inlet;
  bc.outlet_pressure = c.inlet.outlet_pressure;
  fluid = std::make_unique<engine::FluidSolver>(mesh, fp, engine::channel_boundaries(bc));
  grid.dt = c.time.dt;
  grid.steps = c.time.mode == TimeMode::steady ? 0 : std::lround(c.time.t_end / c.time.dt);
  if (c.valve.mode == ValveMode::none) return;
  const engine::RigidLeafletParams valve = leaflet_params(c);
  engine::check_leaflet_fits(valve, mesh);
  leaflet = std::make_unique<engine::RigidLeaflet>(valve);
  if (c.time.mode == TimeMode::transient) fsi = std::make_unique<engine::FsiSolver>(*fluid, *leaflet, fsi_params(c));
}

}  // namespace study
