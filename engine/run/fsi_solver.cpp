#include "engine/run/fsi_solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/common/stopwatch.hpp"

namespace engine {

FsiSolver::FsiSolver(FluidSolver& fluid, Structure& structure, const FsiParams& params)
    : fluid_(fluid), structure_(structure), params_(params), locator_(fluid.mesh()),
      constrained_(fluid.params().linear_solver, params.augmented_solve) {
  validate(params_.coupling);
  relaxation_ = make_relaxation(params_.coupling);
  sampling_ = sample_surface(structure_.surface(structure_.state()), params_.closed_surface, fluid_.mesh(), locator_,
                             params_.spacing_factor);
  interpolation_ = place_surface(structure_.state());
  multipliers_ = Eigen::VectorXd::Zero(2 * interpolation_.size());
  previous_velocities_ = structure_.state().velocities;
}

SurfaceInterpolation FsiSolver::place_surface(const StructureState& kinematics) {
  const auto start = Clock::now();
  // Every rebuild is checked: garbage forces from a singular multiplier block must stop the run.
  SurfaceInterpolation k = interpolate_at(place_points(structure_.surface(kinematics), sampling_), fluid_.mesh(), locator_);
  report_.multiplier_conditioning = check_multiplier_conditioning(k, fluid_.is_dirichlet());
  placement_seconds_ += seconds_since(start);
  return k;
}

PressureEnrichment FsiSolver::enrich(const StructureState& kinematics) {
  const auto start = Clock::now();
  PressureEnrichment e(fluid_, structure_.surface(kinematics), params_.closed_surface, params_.enrichment);
  placement_seconds_ += seconds_since(start);
  return e;
}

Eigen::VectorXd FsiSolver::surface_velocity(const StructureState& kinematics, const SurfaceInterpolation& k) const {
  Eigen::VectorXd u(2 * k.size());
  for (int i = 0; i < k.size(); ++i) u.segment<2>(2 * i) = structure_.surface_velocity(kinematics, k.points[i]);
  return u;
}

StructureLoad FsiSolver::load_of(const SurfaceInterpolation& k, const Eigen::VectorXd& multipliers) const {
  const SurfaceLoad s = surface_load(k, multipliers, params_.moment_centre);
  StructureLoad load;
  load.moment = s.moment;
  load.force = s.force;
  return load;
}

FsiSolver::Evaluation FsiSolver::evaluate(const Eigen::VectorXd& omega, double t_new, double dt,
                                          Refactorise refactorise) {
  Evaluation e;
  const StructureState kinematics = structure_.kinematic_state(omega, t_new, dt);
  e.interpolation = place_surface(kinematics);
  e.enrichment = enrich(kinematics);
  e.fluid = constrained_.solve(fluid_, e.interpolation, surface_velocity(kinematics, e.interpolation), refactorise,
                               &e.enrichment);
  e.load = load_of(e.interpolation, e.fluid.multipliers);
  e.trial = structure_.trial(e.load, t_new, dt);
  return e;
}

void FsiSolver::accept(const Evaluation& e, double t_new) {
  report_.multiplier_conditioning = check_multiplier_conditioning(e.interpolation, fluid_.is_dirichlet());
  fluid_.accept(e.fluid.state, t_new, e.fluid.constraint_power, &e.fluid.energy_correction);
  report_.enriched_unknowns = e.enrichment.size();
  previous_velocities_ = structure_.state().velocities;
  structure_.commit(e.trial);
  interpolation_ = e.interpolation;
  multipliers_ = e.fluid.multipliers;
  report_.load = e.load;
  report_.surface_power = e.fluid.constraint_power;
}

void FsiSolver::step_implicit(double t_new, double dt, Refactorise refactorise) {
  Evaluation last;
  bool first = true;
  const auto response = [&](const Eigen::VectorXd& omega) {
    last = evaluate(omega, t_new, dt, first ? refactorise : Refactorise::if_needed);
    first = false;
    return last.trial.velocities;
  };
  // Reset the acceleration when the trial's contact state differs from the previous trial's.
  std::vector<Contact> previous_contacts = structure_.state().contacts;
  const auto contact_changed = [&] {
    const bool changed = last.trial.contacts != previous_contacts;
    previous_contacts = last.trial.contacts;
    return changed;
  };
  const CouplingResult r = solve_fixed_point(t_new, structure_.state().velocities, response, *relaxation_,
                                             params_.coupling, contact_changed);
  report_.coupling_iterations = r.iterations;
  report_.residual_history = r.residual_history;
  accept(last, t_new);
}

Eigen::VectorXd FsiSolver::moment_row(const SurfaceInterpolation& k, Eigen::Index unknowns) const {
  // M = sum_i r_i × λ_i = sum_i (r_x λ_y − r_y λ_x), the multipliers last (surface_load).
  Eigen::VectorXd row = Eigen::VectorXd::Zero(unknowns);
  const Eigen::Index first = unknowns - 2 * k.size();
  for (int i = 0; i < k.size(); ++i) {
    const Vector2 r = k.points[i] - params_.moment_centre;
    row[first + SurfaceInterpolation::row(i, 0)] = -r.y();
    row[first + SurfaceInterpolation::row(i, 1)] = r.x();
  }
  return row;
}

void FsiSolver::step_geometry_explicit(double t_new, double dt, Refactorise refactorise) {
  // Surface at the position extrapolated from ω^n, ω^{n-1}; the fluid is then affine in ω:
  // solution(ω) = s_0 + ω s_1 with s_0 for u_Σ = 0 and s_1 for the unit rotation's u_Σ (b = 0).
  const Eigen::VectorXd omega_n = structure_.state().velocities;
  const Eigen::VectorXd predicted = 2.0 * omega_n - previous_velocities_;
  const StructureState kinematics = structure_.kinematic_state(predicted, t_new, dt);
  Evaluation e;
  e.interpolation = place_surface(kinematics);
  e.enrichment = enrich(kinematics);
  constrained_.prepare(fluid_, e.interpolation, refactorise, &e.enrichment);
  const int m = 2 * e.interpolation.size();
  const auto unit_motion_rhs = [&] {  // u_Σ of ω = 1, b = 0
    StructureState unit = kinematics;
    unit.velocities = Eigen::VectorXd::Ones(1);
    return constrained_.rhs_of(Eigen::VectorXd::Zero(fluid_.rhs().size()), surface_velocity(unit, e.interpolation));
  };
  const auto unit_motion_solve = [&] { return constrained_.solve_augmented(unit_motion_rhs(), 1); };
  const auto finish = [&](const Eigen::VectorXd& x, const StructureState& trial, const StructureLoad& load,
                          double residual) {
    report_.coupling_iterations = 1;
    report_.residual_history = {residual};
    e.fluid = constrained_.split(fluid_, e.interpolation, x, &e.enrichment);
    e.trial = trial;
    e.load = load;
    accept(e, t_new);
  };

  if (!structure_.responds_to_load()) {
    // Prescribed (or fixed) motion: the kinematic state is the step's exact one, whatever the
    // load, so one solve with the surface at its own velocity: the split below, x0 + ω x1, in one
    // right-hand side (its second solve is redundant here).
    const Eigen::VectorXd x = constrained_.solve_augmented(
        constrained_.rhs_of(fluid_.rhs(), surface_velocity(kinematics, e.interpolation), &e.enrichment));
    const StructureLoad load = load_of(e.interpolation, x.tail(m));
    return finish(x, structure_.trial(load, t_new, dt), load, 0.0);
  }
  const Eigen::VectorXd step_rhs = constrained_.rhs_of(fluid_.rhs(), Eigen::VectorXd::Zero(m), &e.enrichment);
  Eigen::VectorXd x0, x1, joint;
  // Moving, with ω^{n+1} = offset + per_moment M(λ): one solve for (u, p, e, λ, ω) together.
  const std::optional<AffineAnswer> answer = params_.joint_velocity_solve && omega_n.size() == 1 && omega_n[0] != 0.0
                                                 ? structure_.affine_answer(t_new, dt)
                                                 : std::nullopt;
  const Eigen::Index unknowns = step_rhs.size();
  if (answer) {
    // ω^{n+1}'s size, for the weight of its row, with a floor of 0.1 rad/s (the leaflet swings at
    // 1-20 rad/s): where it leaves a stop or turns, ω is 1e-4 rad/s, and a row weighed by that much
    // (1e8 against the fluid's) stalled GMRES at 1e-9 (FsiGeometryExplicit.JointSolveHoldsWhereTheLeafletLeavesItsStop).
    // The floor still holds ω to 1e-13 rad/s.
    const double omega_scale = std::max({std::abs(omega_n[0]), std::abs(previous_velocities_[0]), 0.1});
    try {
      joint = constrained_.solve_augmented_with_scalar(
          step_rhs, unit_motion_rhs(), answer->per_moment * moment_row(e.interpolation, unknowns), answer->offset,
          omega_scale);
    } catch (const LinearSolverError&) {
      joint.resize(0);  // GMRES did not converge even on fresh factors: the two solves below
    }
  }
  if (answer && joint.size() > 0) {
    const double omega = joint[unknowns];
    Eigen::VectorXd x = joint.head(unknowns);
    const StructureLoad load = load_of(e.interpolation, x.tail(m));
    const StructureState trial = structure_.trial(load, t_new, dt);
    // Off the stops the structure answers the solve's ω, to the tolerance; a clamp (a stop reached)
    // answers 0, and the split below finds the clamped step from x and x1.
    const double residual = std::abs(trial.velocities[0] - omega);
    if (residual <= 1e-8 * std::max(std::abs(omega), std::abs(omega_n[0]))) return finish(x, trial, load, residual);
    x1 = unit_motion_solve();
    x0 = x - omega * x1;
  } else {
    x0 = constrained_.solve_augmented(step_rhs);
  }
  const StructureLoad m0 = load_of(e.interpolation, x0.tail(m));
  // At rest (ω^n = 0) with M0 holding the leaflet where it is (on a stop, or fixed), the secant
  // below starts and ends at ω = 0 without reading M1: the unit-motion solve is skipped, and the
  // result is x0 exactly as before (x0 + 0 x1). It halves the solves of a resting step.
  const bool rests = omega_n[0] == 0.0 && structure_.trial(m0, t_new, dt).velocities[0] == 0.0;
  StructureLoad m1;
  if (rests)
    x1 = Eigen::VectorXd::Zero(x0.size());
  else if (x1.size() == 0)
    x1 = unit_motion_solve();
  if (!rests) m1 = load_of(e.interpolation, x1.tail(m));
  // The structure answers each load; with M(ω) = M0 + ω M1 the exact fixed point of the scalar
  // mid-point equation is found by the secant method in two evaluations (it is linear in ω
  // unless a stop clamps it, and a clamp gives ω = 0 whatever the load).
  const auto trial_for = [&](double omega) {
    StructureLoad load;
    load.moment = m0.moment + omega * m1.moment;
    load.force = m0.force + omega * m1.force;
    return std::pair{structure_.trial(load, t_new, dt), load};
  };
  double omega_a = omega_n[0];
  double residual_a = trial_for(omega_a).first.velocities[0] - omega_a;
  double omega = omega_a + residual_a;
  auto [trial, load] = trial_for(omega);
  const double residual_b = trial.velocities[0] - omega;
  if (std::abs(residual_b - residual_a) > 0.0) omega = omega - residual_b * (omega - omega_a) / (residual_b - residual_a);
  std::tie(trial, load) = trial_for(omega);
  const double residual = std::abs(trial.velocities[0] - omega);
  omega = trial.velocities[0];  // the structure's answer (0 when clamped at a stop)
  const Eigen::VectorXd x = x0 + omega * x1;
  finish(x, trial, load_of(e.interpolation, x.tail(m)), residual);
}

namespace {

constexpr double coupling_layout = 1.0;

// Reads the coupling block front to back; every shortfall is one clear error.
class Cursor {
 public:
  explicit Cursor(std::span<const double> data) : data_(data) {}
  double next(const char* what) {
    if (position_ >= data_.size())
      throw InvalidInput("coupling checkpoint", std::to_string(data_.size()) + " values",
                         std::string("ends before ") + what);
    return data_[position_++];
  }
  std::size_t count(const char* what) {
    const double value = next(what);
    if (!(value >= 0.0 && value <= static_cast<double>(data_.size()) && value == std::floor(value)))
      throw InvalidInput(std::string("coupling checkpoint ") + what, to_text(value), "not a valid count");
    return static_cast<std::size_t>(value);
  }
  Eigen::VectorXd vector(const char* what) {
    const std::size_t n = count(what);
    Eigen::VectorXd v(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) v[static_cast<Eigen::Index>(i)] = next(what);
    return v;
  }
  bool done() const { return position_ == data_.size(); }

 private:
  std::span<const double> data_;
  std::size_t position_ = 0;
};

void push_vector(std::vector<double>& d, const Eigen::VectorXd& v) {
  d.push_back(static_cast<double>(v.size()));
  d.insert(d.end(), v.data(), v.data() + v.size());
}

}  // namespace

std::vector<double> FsiSolver::checkpoint_data() const {
  std::vector<double> d{coupling_layout, params_.closed_surface ? 1.0 : 0.0,
                        static_cast<double>(sampling_.fractions.size())};
  d.insert(d.end(), sampling_.fractions.begin(), sampling_.fractions.end());
  d.push_back(static_cast<double>(interpolation_.points.size()));
  for (const Point& x : interpolation_.points) d.insert(d.end(), {x.x(), x.y()});
  push_vector(d, multipliers_);
  push_vector(d, previous_velocities_);
  if (const auto* aitken = dynamic_cast<const AitkenRelaxation*>(relaxation_.get())) {
    d.insert(d.end(), {1.0, aitken->state().relaxation});
    push_vector(d, aitken->state().previous_residual);
  } else {
    d.insert(d.end(), {0.0, relaxation_->relaxation(), 0.0});
  }
  d.insert(d.end(), {static_cast<double>(report_.coupling_iterations), report_.load.moment, report_.load.force.x(),
                     report_.load.force.y(), report_.surface_power, report_.multiplier_conditioning});
  d.push_back(static_cast<double>(report_.residual_history.size()));
  d.insert(d.end(), report_.residual_history.begin(), report_.residual_history.end());
  return d;
}

void FsiSolver::restore_checkpoint_data(std::span<const double> fluid, std::span<const double> structure,
                                        std::span<const double> coupling) {
  Cursor c(coupling);
  const double layout = c.next("the layout version");
  if (layout != coupling_layout)
    throw InvalidInput("coupling checkpoint layout", to_text(layout), "expected " + to_text(coupling_layout));
  const bool closed = c.next("the surface kind") != 0.0;
  if (closed != params_.closed_surface)
    throw InvalidInput("fsi.closed_surface", params_.closed_surface ? "true" : "false",
                       "differs from the checkpoint's surface");
  const std::size_t fractions = c.count("the multiplier sampling");
  if (fractions != sampling_.fractions.size())
    throw InvalidInput("multiplier points", std::to_string(sampling_.fractions.size()),
                       "the checkpoint has " + std::to_string(fractions) + " (another mesh or structure)");
  for (std::size_t i = 0; i < fractions; ++i) {
    const double f = c.next("the multiplier sampling");
    if (std::memcmp(&f, &sampling_.fractions[i], sizeof f) != 0)
      throw InvalidInput("multiplier point fraction", to_text(sampling_.fractions[i]),
                         "differs from the checkpoint's " + to_text(f));
  }
  const std::size_t points = c.count("the surface points");
  if (points != fractions)
    throw InvalidInput("coupling checkpoint surface points", std::to_string(points),
                       "expected " + std::to_string(fractions));
  std::vector<Point> x(points);
  for (auto& p : x) {
    const double px = c.next("the surface points");
    p = Point(px, c.next("the surface points"));
  }
  Eigen::VectorXd multipliers = c.vector("the multipliers");
  if (multipliers.size() != static_cast<Eigen::Index>(2 * points))
    throw InvalidInput("coupling checkpoint multipliers", std::to_string(multipliers.size()),
                       "expected " + std::to_string(2 * points));
  Eigen::VectorXd previous = c.vector("the previous velocities");
  if (previous.size() != structure_.interface_size())
    throw InvalidInput("coupling checkpoint previous velocities", std::to_string(previous.size()),
                       "expected the interface size " + std::to_string(structure_.interface_size()));
  const double kind = c.next("the acceleration");
  AitkenState aitken_state;
  aitken_state.relaxation = c.next("the relaxation");
  aitken_state.previous_residual = c.vector("the Aitken residual");
  auto* aitken = dynamic_cast<AitkenRelaxation*>(relaxation_.get());
  if ((kind == 1.0) != (aitken != nullptr) || (kind != 0.0 && kind != 1.0))
    throw InvalidInput("coupling.acceleration", aitken ? "aitken" : "constant",
                       "differs from the checkpoint's (" + to_text(kind) + ": 1 aitken, 0 constant)");
  FsiStepReport report;
  report.coupling_iterations = static_cast<int>(c.next("the report"));
  report.load.moment = c.next("the report");
  const double fx = c.next("the report");
  report.load.force = Vector2(fx, c.next("the report"));
  report.surface_power = c.next("the report");
  report.multiplier_conditioning = c.next("the report");
  const std::size_t history = c.count("the residual history");
  for (std::size_t i = 0; i < history; ++i) report.residual_history.push_back(c.next("the residual history"));
  if (!c.done())
    throw InvalidInput("coupling checkpoint", std::to_string(coupling.size()) + " values", "has trailing values");

  const std::size_t fluid_size = fluid_.checkpoint_data().size();
  if (fluid.size() != fluid_size)
    throw InvalidInput("fluid checkpoint size", std::to_string(fluid.size()),
                       "expected " + std::to_string(fluid_size) + " (another mesh)");
  SurfaceInterpolation interpolation = interpolate_at(x, fluid_.mesh(), locator_);
  if (aitken) aitken->restore(aitken_state);
  structure_.restore_checkpoint_data(structure);
  fluid_.restore_checkpoint_data(fluid);
  interpolation_ = std::move(interpolation);
  multipliers_ = std::move(multipliers);
  previous_velocities_ = std::move(previous);
  report_ = std::move(report);
}

void FsiSolver::request_refactorisation() {
  fluid_.request_refactorisation();
  constrained_.request_refactorisation();
  steps_on_factorisation_ = 0;
  last_iterations_per_solve_ = 0;
  last_step_iterations_ = 0;
  iterations_on_factorisation_ = 0;
}

Refactorise FsiSolver::scheduled_refactorisation() const {
  const LinearSolverParams& ls = fluid_.params().linear_solver;
  const bool on_motion = params_.augmented_solve == AugmentedSolve::monolithic && params_.refactorise_every_step;
  const bool aged = steps_on_factorisation_ >= ls.refactorisation_interval;
  const bool by_need = params_.augmented_solve != AugmentedSolve::monolithic && ls.refactorise_above_iterations > 0;
  const bool needed = by_need && last_iterations_per_solve_ > ls.refactorise_above_iterations;
  // By cost while the augmented LU serves: with K steps on it, S GMRES iterations in them and
  // the factorisation worth F, the mean cost per step is (F + S) / K; once the last step alone
  // costs that much, a further step on the aging LU (whose GMRES count grows with its age) would
  // raise the mean, and a fresh LU starts a cheaper round. The by-need threshold, when set too,
  // still acts: either rule refactorises.
  if (ls.refactorisation_cost > 0.0 && params_.augmented_solve != AugmentedSolve::bordered &&
      constrained_.active() == AugmentedSolve::monolithic && steps_on_factorisation_ > 0) {
    const bool dearer = static_cast<double>(last_step_iterations_ * steps_on_factorisation_) >=
                        ls.refactorisation_cost + static_cast<double>(iterations_on_factorisation_);
    return aged || dearer || needed ? Refactorise::always : on_motion ? Refactorise::if_moved : Refactorise::if_needed;
  }
  if (by_need) return aged || needed ? Refactorise::always : Refactorise::if_needed;
  return fluid_.refactorises_at(fluid_.steps_taken() + 1) ? Refactorise::always
         : on_motion                                      ? Refactorise::if_moved
                                                          : Refactorise::if_needed;
}

void FsiSolver::note_solver_use(const ConstrainedSolverCounts& before) {
  const ConstrainedSolverCounts& now = constrained_.counts();
  // A factorisation during the step (scheduled, the first, or a GMRES fallback) starts the count.
  const bool factorised = now.factorisations != factorisations_seen_;
  steps_on_factorisation_ = factorised ? 1 : steps_on_factorisation_ + 1;
  factorisations_seen_ = now.factorisations;
  // A step that factorised starts the cost count at zero: its GMRES iterations (a failed attempt
  // before a fallback's factorisation, or an implicit step's later iterates) are not charged to
  // the new factorisation.
  last_step_iterations_ = factorised ? 0 : now.krylov_iterations - before.krylov_iterations;
  iterations_on_factorisation_ = (factorised ? 0 : iterations_on_factorisation_) + last_step_iterations_;
  const long solves = now.krylov_solves - before.krylov_solves;
  last_iterations_per_solve_ =
      solves > 0 ? static_cast<double>(now.krylov_iterations - before.krylov_iterations) / static_cast<double>(solves) : 0.0;
}

const FsiStepReport& FsiSolver::step(double t_new, double dt) {
  const Refactorise refactorise = scheduled_refactorisation();
  const ConstrainedSolverCounts before = constrained_.counts();
  if (fluid_.params().pressure_stabilisation_form == PressureStabilisationForm::projected)
    fluid_.exclude_from_pressure_projection(
        cut_triangle_flags(fluid_.mesh(), structure_.surface(structure_.state()), params_.closed_surface));
  fluid_.assemble(t_new, dt);
  if (params_.scheme == CouplingScheme::implicit && structure_.responds_to_load())
    step_implicit(t_new, dt, refactorise);
  else
    step_geometry_explicit(t_new, dt, refactorise);
  note_solver_use(before);
  return report_;
}

}  // namespace engine
