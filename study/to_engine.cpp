#include "study/to_engine.hpp"

#include <array>
#include <stdexcept>
#include <cmath>
#include <utility>

#include "study/config_rules.hpp"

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

engine::TimeFunction inlet_pressure(const InletConfig& inlet) {
  if (inlet.kind == InletKind::constant) return [p = inlet.pressure](double) { return p; };
  const engine::PaperPulse pulse{inlet.p0, inlet.t1, inlet.t2, inlet.t3, inlet.t4};
  pulse.validate();
  return pulse;
}

engine::ChannelMeshParams mesh_of(const CaseConfig& c) {
  engine::ChannelMeshParams p;
  p.length = c.geometry.length;
  p.height = c.geometry.height;
  p.h = c.mesh.h;
  if (c.mesh.refinement > 1.0)
    p.x_refinement = engine::GradedRegion{c.mesh.refine_begin, c.mesh.refine_end, c.mesh.refinement, 0.5};
  if (c.mesh.refinement > 1.0 && c.mesh.refine_y_end > 0.0)
    p.y_refinement = engine::GradedRegion{0.0, c.mesh.refine_y_end, c.mesh.refinement, 0.1};
  if (c.mesh.leaflet_refinement > 1.0)
    p.leaflet_region = engine::LeafletRegion{.hinge = engine::Point(c.valve.hinge_x, c.valve.hinge_y),
                                             .length = c.valve.length,
                                             .margin = c.mesh.leaflet_margin,
                                             .refinement = c.mesh.leaflet_refinement};
  if (detail::varies_along_x(c.geometry))
    p.wall_profile = [g = c.geometry](double x) { return detail::wall_height(g, x); };
  return p;
}

engine::FluidParams fluid_of(const CaseConfig& c) {
  engine::FluidParams p;
  p.rho = c.fluid.rho;
  p.eta = c.fluid.eta;
  p.convection = c.fluid.convection;
  p.supg = c.fluid.supg;
  p.supg_time_scale = c.fluid.supg_tau == SupgTauKind::transient;
  p.time_scheme = c.time.integrator == TimeIntegratorKind::bdf2 ? engine::TimeScheme::bdf2 : engine::TimeScheme::euler;
  p.pressure_stabilisation = c.fluid.pressure_stabilisation;
  p.pressure_stabilisation_form = c.fluid.pressure_stabilisation_form == PressureStabilisationKind::projected
                                      ? engine::PressureStabilisationForm::projected
                                      : engine::PressureStabilisationForm::full;
  p.linear_solver.refactorisation_interval = c.fluid.refactorisation_interval;
  p.linear_solver.refactorise_above_iterations = c.fluid.refactorise_above_iterations;
  p.linear_solver.refactorisation_cost = c.fluid.refactorisation_cost;
  return p;
}

engine::RigidLeafletParams leaflet_of(const CaseConfig& c) {
  const ValveConfig& v = c.valve;
  engine::RigidLeafletParams p;
  p.hinge = engine::Point(v.hinge_x, v.hinge_y);
  p.length = v.length;
  p.inertia = v.inertia;
  p.block_deg = v.block_deg;
  p.max_deg = v.max_deg;
  p.theta0_deg = v.theta0_deg;
  p.initial_time = 0.0;
  p.time_scheme = c.time.integrator == TimeIntegratorKind::bdf2 ? engine::TimeScheme::bdf2 : engine::TimeScheme::euler;
  if (v.mode == ValveMode::fixed) {
    p.mode = engine::MotionMode::fixed;
    p.fixed_theta_deg = v.fixed_deg;
  } else if (v.mode == ValveMode::prescribed) {
    p.mode = engine::MotionMode::prescribed;
    p.prescribed_theta_deg = periodic_table(v.prescribed_times, v.prescribed_deg);
  } else {
    p.mode = engine::MotionMode::free;
  }
  return p;
}

engine::FsiParams coupling_of(const CaseConfig& c) {
  engine::FsiParams p;
  const CouplingConfig& k = c.coupling;
  p.scheme = k.scheme == CouplingSchemeKind::implicit ? engine::CouplingScheme::implicit
                                                      : engine::CouplingScheme::geometry_explicit;
  p.coupling.relative_tolerance = k.tolerance;
  p.coupling.absolute_tolerance = k.absolute_tolerance;
  p.coupling.max_iterations = k.max_iterations;
  p.coupling.acceleration = k.acceleration == AccelerationKind::aitken ? engine::CouplingParams::Acceleration::aitken
                                                                       : engine::CouplingParams::Acceleration::constant;
  p.augmented_solve = k.augmented_solve == AugmentedSolveKind::bordered     ? engine::AugmentedSolve::bordered
                      : k.augmented_solve == AugmentedSolveKind::monolithic ? engine::AugmentedSolve::monolithic
                                                                             : engine::AugmentedSolve::adaptive;
  p.coupling.constant_relaxation = k.relaxation;
  p.spacing_factor = c.surface.spacing_factor;
  p.coupling.aitken.initial_relaxation = k.relaxation;
  p.enrichment.jump = c.surface.pressure_jump == PressureJumpKind::heaviside ? engine::PressureJump::heaviside
                                                                             : engine::PressureJump::none;
  p.enrichment.tip_rule = c.surface.tip_rule == TipRuleKind::extended      ? engine::TipRule::extended
                          : c.surface.tip_rule == TipRuleKind::tip_element ? engine::TipRule::tip_element
                                                                           : engine::TipRule::crack;
  return p;
}

// Engine parameter names that are not the protocol's: engine name -> protocol path.
constexpr std::array<std::pair<std::string_view, std::string_view>, 30> kRenamed{{
    {"mesh.length", "geometry.length"},
    {"mesh.height", "geometry.height"},
    {"mesh.wall_profile", "geometry.sinus_amplitude"},
    {"mesh.x_refinement.begin", "mesh.refine_begin"},
    {"mesh.x_refinement.end", "mesh.refine_end"},
    {"mesh.x_refinement.refinement", "mesh.refinement"},
    {"mesh.y_refinement.end", "mesh.refine_y_end"},
    {"mesh.y_refinement.refinement", "mesh.refinement"},
    {"mesh.leaflet_region.refinement", "mesh.leaflet_refinement"},
    {"mesh.leaflet_region.margin", "mesh.leaflet_margin"},
    {"mesh.leaflet_region.hinge", "valve.hinge_x"},
    {"mesh.leaflet_region.length", "valve.length"},
    {"linear_solver.refactorisation_interval", "fluid.refactorisation_interval"},
    {"linear_solver.refactorise_above_iterations", "fluid.refactorise_above_iterations"},
    {"linear_solver.refactorisation_cost", "fluid.refactorisation_cost"},
    {"pulse.t1", "inlet.t1"},
    {"pulse.t2", "inlet.t2"},
    {"pulse.t3", "inlet.t3"},
    {"pulse.t4", "inlet.t4"},
    {"valve.fixed_theta_deg", "valve.fixed_deg"},
    {"valve.hinge", "valve.hinge_y"},
    {"coupling.relative_tolerance", "coupling.tolerance"},
    {"pulse.ejected_volume", "inlet.stroke_volume"},
    {"pulse.ejection_time", "inlet.ejection_time"},
    {"pulse.closing_volume", "inlet.closing_volume"},
    {"pulse.closing_time", "inlet.closing_time"},
    {"pulse.period", "inlet.t4"},
    {"coupling.constant_relaxation", "coupling.relaxation"},
    {"coupling.aitken.initial_relaxation", "coupling.relaxation"},
    {"time.steps", "time.t_end"},
}};

// Engine names that are protocol paths as they are.
constexpr std::array<std::string_view, 18> kSame{{"mesh.h", "fluid.rho", "fluid.eta", "fluid.convection",
                                                  "fluid.pressure_stabilisation", "valve.length", "valve.inertia",
                                                  "valve.block_deg", "valve.max_deg", "valve.theta0_deg",
                                                  "valve.mode", "coupling.absolute_tolerance",
                                                  "coupling.max_iterations", "time.dt", "output.checkpoint_every",
                                                  "coupling.acceleration", "valve.hinge_x", "surface.spacing_factor"}};

}  // namespace

engine::CaseInput to_case_input(const CaseConfig& c, const std::filesystem::path& folder) {
  engine::CaseInput in;
  in.mesh = mesh_of(c);
  in.fluid = fluid_of(c);
  if (c.inlet.kind == InletKind::ejection_flow) {
    const InletConfig& i = c.inlet;
    const engine::EjectionPulse pulse{i.stroke_volume, i.ejection_time, i.closing_volume, i.closing_time, i.t4};
    pulse.validate();
    in.boundaries.inlet_flow_rate = [pulse](double t) { return 0.5 * pulse(t); };  // the half channel
  } else {
    in.boundaries.inlet_pressure = inlet_pressure(c.inlet);
  }
  in.boundaries.outlet_pressure = c.inlet.outlet_pressure;
  if (c.valve.mode != ValveMode::none) in.structure = leaflet_of(c);
  in.coupling = coupling_of(c);
  const bool steady = c.time.mode == TimeMode::steady;
  in.time.mode = steady ? engine::TimeMode::steady : engine::TimeMode::transient;
  in.time.grid.dt = c.time.dt;
  in.time.grid.steps = steady ? 0 : std::lround(c.time.t_end / c.time.dt);
  in.output.folder = folder;
  in.output.snapshot_times = c.output.snapshot_times;
  in.output.checkpoint_every = c.output.checkpoint_every;
  return in;
}

engine::bodyfitted::BodyFittedCase to_body_fitted_case(const CaseConfig& c, double t_end) {
  engine::bodyfitted::BodyFittedCase b;
  b.mesh.length = c.geometry.length;
  b.mesh.height = c.geometry.height;
  b.mesh.hinge_x = c.valve.hinge_x;
  b.mesh.leaflet_length = c.valve.length;
  b.mesh.theta_deg = c.valve.fixed_deg;
  b.mesh.h = c.reference.h;
  b.rho = c.fluid.rho;
  b.eta = c.fluid.eta;
  b.convection = c.fluid.convection;
  b.inlet_pressure = c.inlet.pressure;
  b.outlet_pressure = c.inlet.outlet_pressure;
  if (c.time.mode == TimeMode::transient) {
    if (!(t_end > 0)) throw std::invalid_argument("to_body_fitted_case: a transient case needs the run's t_end > 0");
    b.inlet_pressure_t = inlet_pressure(c.inlet);
    b.t_end = t_end;
    b.dt = c.time.dt;
    b.time_scheme =
        c.time.integrator == TimeIntegratorKind::bdf2 ? engine::TimeScheme::bdf2 : engine::TimeScheme::euler;
    b.semi_implicit = true;  // the engine's step: convection advected by the previous velocity
  }
  return b;  // symmetric form, u_y = 0 on the inlet, outlet backflow term: the engine's channel defaults
}

std::string protocol_path(std::string_view engine_parameter) {
  for (const auto& [engine_name, path] : kRenamed)
    if (engine_name == engine_parameter) return std::string(path);
  for (const auto& name : kSame)
    if (name == engine_parameter) return std::string(name);
  if (engine_parameter == "snapshot time") return "output.snapshot_times";
  return {};
}

std::string protocol_message(const engine::InvalidInput& error) {
  const std::string path = protocol_path(error.parameter());
  if (path.empty()) return error.what();
  return path + " = " + error.value() + ": " + error.reason();
}

double inlet_period(const CaseConfig& config) {
  return periodic(config.inlet.kind) ? config.inlet.t4 : config.time.t_end;
}

}  // namespace study
