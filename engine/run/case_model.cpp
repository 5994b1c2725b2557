#include "engine/run/case_model.hpp"

#include "engine/common/errors.hpp"
#include "engine/common/stopwatch.hpp"
#include "engine/run/valve_geometry.hpp"

namespace engine {

namespace {

FsiParams coupling_about_the_hinge(const CaseInput& input) {
  FsiParams p = input.coupling;
  if (input.structure) p.moment_centre = input.structure->hinge;
  return p;
}

}  // namespace

CaseModel::CaseModel(const CaseInput& input)
    : input_(input), mesh_(make_half_channel(input.mesh)), probe_(mesh_) {
  ChannelBoundaryOptions boundaries = input.boundaries;
  boundaries.inlet_height = input.mesh.wall_profile ? input.mesh.wall_profile(0.0) : input.mesh.height;
  fluid_ = std::make_unique<FluidSolver>(mesh_, input.fluid, channel_boundaries(boundaries));
  if (!input.structure) return;
  check_leaflet_fits(*input.structure, mesh_);
  leaflet_ = std::make_unique<RigidLeaflet>(*input.structure);
  if (input.time.mode == TimeMode::transient)
    fsi_ = std::make_unique<FsiSolver>(*fluid_, *leaflet_, coupling_about_the_hinge(input));
  previous_structure_energy_ = leaflet_->kinetic_energy(leaflet_->state());
}

void CaseModel::step(double t_new, double dt) {
  const auto start = Clock::now();
  if (fsi_) fsi_->step(t_new, dt);
  else fluid_->step(t_new, dt);
  step_seconds_ = seconds_since(start);
}

void CaseModel::solve_steady() {
  const auto start = Clock::now();
  if (leaflet_) steady_ = solve_steady_valve(*fluid_, *leaflet_, coupling_about_the_hinge(input_));
  else fluid_->solve_steady(SteadyParams{});
  step_seconds_ = seconds_since(start);
}

StepRecord CaseModel::record(long n, double t) {
  const EnergyBudget& e = fluid_->energy();
  const BoundaryFlux* inlet = e.boundary("inlet");
  const BoundaryFlux* outlet = e.boundary("outlet");
  StepRecord r;
  r.step = n;
  r.t = t;
  // A flow-driven inlet has no imposed pressure: its section-mean pressure stands for it.
  if (input_.boundaries.inlet_flow_rate) r.p_in = probe_.integrate_section(fluid_->state(), 0.0).mean_pressure;
  else r.p_in = input_.boundaries.inlet_pressure ? input_.boundaries.inlet_pressure(t) : 0.0;
  r.Q_in = -inlet->flow_rate;
  r.Q_out = outlet->flow_rate;
  r.E_k = e.kinetic_energy;
  r.dEk_dt = e.kinetic_energy_rate;
  r.dEh_dt = e.history_energy_rate;
  r.P_in = inlet->power_in();
  r.P_out = -outlet->power_in();
  r.P_visc = e.viscous_dissipation;
  r.P_valve = e.constraint_power;
  r.D_time = e.time_dissipation;
  r.D_pstab = e.pressure_stabilisation_total();
  r.D_pstab_cut_minus = e.pressure_stabilisation_cut_minus;
  r.D_pstab_cut_plus = e.pressure_stabilisation_cut_plus;
  r.D_supg = e.supg_work;
  r.D_backflow = e.backflow_dissipation();
  r.P_num = e.residual();
  r.leakage = r.p_in * r.Q_in != 0.0 ? e.pressure_stabilisation_total() / (r.p_in * r.Q_in) : 0.0;
  if (leaflet_) {
    const StructureState& s = leaflet_->state();
    const double dt = input_.time.mode == TimeMode::steady ? 0.0 : input_.time.grid.dt;
    r.theta = RigidLeaflet::theta_deg(s);
    r.omega = RigidLeaflet::omega(s);
    r.tip_y = leaflet_->tip(s).y();
    r.contact = static_cast<int>(RigidLeaflet::contact(s));
    r.Q_valve = probe_.integrate_section(fluid_->state(), valve_section_x(leaflet_->params().hinge.x(), input_.mesh.h))
                    .flow_rate;
    r.E_s = leaflet_->kinetic_energy(s);
    r.dEs_dt = dt > 0 ? (r.E_s - previous_structure_energy_) / dt : 0.0;
    r.D_struct = s.dissipation;
    r.dEsh_dt = s.history_power;
    r.P_clamp = dt > 0 ? s.clamp_energy_loss / dt : 0.0;
    previous_structure_energy_ = r.E_s;
    if (fsi_) {
      const FsiStepReport& report = fsi_->report();
      r.moment = report.load.moment;
      r.F_x = report.load.force.x();
      r.F_y = report.load.force.y();
      r.coupling_iterations = report.coupling_iterations;
      r.multiplier_condition = report.multiplier_conditioning;
    } else if (steady_) {
      r.moment = steady_->load.moment;
      r.F_x = steady_->load.force.x();
      r.F_y = steady_->load.force.y();
      r.multiplier_condition = steady_->multiplier_conditioning;
    }
  }
  const contract::PhaseSeconds p = phase_totals();
  r.seconds = p - phase_mark_;
  r.seconds.coupling = step_seconds_;  // not a total: the step's own
  phase_mark_ = p;
  step_seconds_ = 0;
  const contract::SolverWork w = work_totals();
  r.work = w - work_mark_;
  work_mark_ = w;
  return r;
}

contract::SolverWork CaseModel::work_totals() const {
  const SolverCounts& f = fluid_->solver_counts();
  contract::SolverWork w{.factorisations = f.factorisations,
                         .direct_solves = f.direct_solves,
                         .krylov_solves = f.krylov_solves,
                         .krylov_iterations = f.krylov_iterations,
                         .krylov_fallbacks = f.krylov_fallbacks};
  if (fsi_) {
    const ConstrainedSolverCounts& c = fsi_->linear_solver_counts();
    w += {.factorisations = c.factorisations,
          .direct_solves = c.direct_solves,
          .krylov_solves = c.krylov_solves,
          .krylov_iterations = c.krylov_iterations,
          .krylov_fallbacks = c.krylov_fallbacks,
          .column_solves = c.column_solves,
          .monolithic_prepares = c.monolithic_prepares};
  }
  return w;
}

contract::PhaseSeconds CaseModel::phase_totals() const {
  const PhaseTimes& f = fluid_->phase_times();
  contract::PhaseSeconds p;
  p.assembly = f.assembly;
  p.factorisation = f.factorisation;
  p.solve = f.solve;
  if (fsi_) {
    const ConstrainedSolverCounts& c = fsi_->linear_solver_counts();
    p.factorisation += c.factorisation_seconds;
    p.solve += c.solve_seconds;
    p.placement = fsi_->placement_seconds();
  }
  return p;
}

std::optional<SurfaceView> CaseModel::surface() const {
  if (!leaflet_) return std::nullopt;
  SurfaceView v;
  v.closed = false;
  const SurfaceInterpolation* k = fsi_ ? &fsi_->interpolation() : steady_ ? &steady_->interpolation : nullptr;
  const Eigen::VectorXd* lambda = fsi_ ? &fsi_->multipliers() : steady_ ? &steady_->multipliers : nullptr;
  v.points.push_back(leaflet_->surface(leaflet_->state()).front());  // the hinge carries no point
  v.multipliers.insert(v.multipliers.end(), {0.0, 0.0});
  if (!k) return v;
  for (int i = 0; i < k->size(); ++i) {
    v.points.push_back(k->points[i]);
    v.multipliers.insert(v.multipliers.end(), {(*lambda)[2 * i], (*lambda)[2 * i + 1]});
  }
  return v;
}

void CaseModel::write_checkpoint(const std::filesystem::path& file, long step, std::span<const double> extra) const {
  if (fsi_) engine::write_checkpoint(file, *fsi_, step, extra);
  else engine::write_checkpoint(file, *fluid_, step, extra);
}

CheckpointContent CaseModel::read_checkpoint(const std::filesystem::path& file) {
  CheckpointContent content = fsi_ ? engine::read_checkpoint(file, *fsi_) : engine::read_checkpoint(file, *fluid_);
  if (leaflet_) previous_structure_energy_ = leaflet_->kinetic_energy(leaflet_->state());
  return content;
}

void CaseModel::request_refactorisation() {
  if (fsi_) fsi_->request_refactorisation();
  else fluid_->request_refactorisation();
}

}  // namespace engine
