#include "engine/structure/rigid_leaflet.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "engine/common/errors.hpp"

namespace engine {

namespace {

constexpr double radians_per_degree = std::numbers::pi / 180.0;
constexpr double ongoing_end = std::numeric_limits<double>::quiet_NaN();  // ContactInterval::end while it lasts

// Step of the central difference that turns a prescribed θ(t) into ω = −θ̇ [s]: relative to
// max(1 s, |t|), 1e-6 balances truncation (h² θ'''/6 ~ 1e-11 rad/s for a 1 Hz motion) against
// round-off (ε θ / h ~ 1e-10 rad/s).
double derivative_step(double t) { return 1e-6 * std::max(1.0, std::abs(t)); }

void require_finite_positive(double value, const std::string& name) {
  require(std::isfinite(value) && value > 0.0, name, value, "must be positive and finite");
}

}  // namespace

void validate(const RigidLeafletParams& params) {
  if (!params.hinge.allFinite())
    throw InvalidInput("valve.hinge", "(" + to_text(params.hinge.x()) + ", " + to_text(params.hinge.y()) + ")",
                       "must be finite");
  require_finite_positive(params.length, "valve.length");
  require_finite_positive(params.inertia, "valve.inertia");
  require(std::isfinite(params.initial_time), "valve.initial_time", params.initial_time, "must be finite");
  switch (params.mode) {
    case MotionMode::free: {
      require(params.max_deg > 0.0 && params.max_deg <= 90.0, "valve.max_deg", params.max_deg,
              "must lie in (0, 90]");
      require(params.block_deg > 0.0 && params.block_deg < params.max_deg, "valve.block_deg", params.block_deg,
              "must lie in (0, " + to_text(params.max_deg) + ")");
      require(params.theta0_deg >= params.block_deg && params.theta0_deg <= params.max_deg, "valve.theta0_deg",
              params.theta0_deg,
              "must lie within the stops [" + to_text(params.block_deg) + ", " + to_text(params.max_deg) + "]");
      require(std::isfinite(params.omega0), "valve.omega0", params.omega0, "must be finite");
      // At a stop, ω0 may not point into it (ω > 0 closes on θ_block, ω < 0 on θ_max).
      require(!(params.theta0_deg == params.block_deg && params.omega0 > 0.0), "valve.omega0", params.omega0,
              "points into the stop at valve.theta0_deg = valve.block_deg = " + to_text(params.block_deg));
      require(!(params.theta0_deg == params.max_deg && params.omega0 < 0.0), "valve.omega0", params.omega0,
              "points into the stop at valve.theta0_deg = valve.max_deg = " + to_text(params.max_deg));
      break;
    }
    case MotionMode::fixed:
      require(params.fixed_theta_deg > 0.0 && params.fixed_theta_deg <= 90.0, "valve.fixed_theta_deg",
              params.fixed_theta_deg, "must lie in (0, 90]");
      break;
    case MotionMode::prescribed:
      if (!params.prescribed_theta_deg)
        throw InvalidInput("valve.prescribed_theta_deg", "empty", "a function theta(t) is needed in prescribed mode");
      break;
  }
}

RigidLeaflet::RigidLeaflet(RigidLeafletParams params)
    : params_(std::move(params)),
      theta_block_(params_.block_deg * radians_per_degree),
      theta_max_(params_.max_deg * radians_per_degree) {
  validate(params_);
  const double t0 = params_.initial_time;
  switch (params_.mode) {
    case MotionMode::free: {
      const double theta0 = params_.theta0_deg * radians_per_degree;
      // Starting at rest on a stop is a contact (the first step keeps it while M pushes into it).
      Contact contact = Contact::none;
      if (params_.omega0 == 0.0 && params_.theta0_deg == params_.block_deg) contact = Contact::block_stop;
      if (params_.omega0 == 0.0 && params_.theta0_deg == params_.max_deg) contact = Contact::max_stop;
      state_ = make_state(t0, theta0, params_.omega0, contact);
      if (contact != Contact::none) contact_intervals_.push_back({contact, t0});
      break;
    }
    case MotionMode::fixed:
      state_ = make_state(t0, params_.fixed_theta_deg * radians_per_degree, 0.0, Contact::none);
      break;
    case MotionMode::prescribed:
      state_ = prescribed_state(t0);
      break;
  }
}

StructureState RigidLeaflet::make_state(double time, double theta, double omega, Contact contact) const {
  StructureState state;
  state.time = time;
  state.positions = Eigen::VectorXd::Constant(1, theta);
  state.velocities = Eigen::VectorXd::Constant(1, omega);
  state.contacts = {contact};
  return state;
}

StructureState RigidLeaflet::prescribed_state(double time) const {
  const auto& theta_deg = params_.prescribed_theta_deg;
  const double value = theta_deg(time);
  require(value > 0.0 && value <= 90.0, "valve.prescribed_theta_deg", value,
          "must lie in (0, 90] (at t = " + to_text(time) + ")");
  // ω = −dθ/dt at `time` by a central difference of the prescribed function: robust, unlike
  // inverting the mid-point relation, which makes ω oscillate step to step.
  const double h = derivative_step(time);
  const double rate_deg = (theta_deg(time + h) - theta_deg(time - h)) / (2.0 * h);
  require(std::isfinite(rate_deg), "valve.prescribed_theta_deg", rate_deg,
          "derivative must be finite (at t = " + to_text(time) + ")");
  return make_state(time, value * radians_per_degree, -rate_deg * radians_per_degree, Contact::none);
}

StructureState RigidLeaflet::clamped(double time, double theta, double omega) const {
  if (theta <= theta_block_) return make_state(time, theta_block_, 0.0, Contact::block_stop);
  if (theta >= theta_max_) return make_state(time, theta_max_, 0.0, Contact::max_stop);
  return make_state(time, theta, omega, Contact::none);
}

bool RigidLeaflet::second_order_step(double dt) const {
  // At a stop (a clamp set ω to 0) the velocity history is not smooth: the mid-point step releases
  // the leaflet and restarts it. The δt must be the committed step's, bit for bit.
  return params_.time_scheme == TimeScheme::bdf2 && has_previous_ && contact(state_) == Contact::none &&
         state_.time_step == dt;
}

double RigidLeaflet::theta_update(double omega_new, double dt) const {
  if (second_order_step(dt)) return (4.0 * theta(state_) - theta(previous_) - 2.0 * dt * omega_new) / 3.0;
  return theta(state_) - 0.5 * dt * (omega_new + omega(state_));
}

AffineAnswer RigidLeaflet::free_answer(double dt) const {
  // BDF2: 3ω^{n+1} = 4ω^n − ω^{n−1} + 2δt M/J; mid-point: ω^{n+1} = ω^n + δt M/J.
  const double inertia = params_.inertia;
  if (second_order_step(dt))
    return {(4.0 * omega(state_) - omega(previous_)) / 3.0, 2.0 * dt / (3.0 * inertia)};
  return {omega(state_), dt / inertia};
}

std::optional<AffineAnswer> RigidLeaflet::affine_answer(double t_new, double dt) const {
  require(std::isfinite(dt) && dt > 0.0, "dt", dt, "must be positive and finite");
  require(std::isfinite(t_new), "t_new", t_new, "must be finite");
  // On a stop the answer is a release rule (the moment's sign), not affine.
  if (params_.mode != MotionMode::free || contact(state_) != Contact::none) return std::nullopt;
  return free_answer(dt);
}

StructureState RigidLeaflet::free_trial(double moment, double t_new, double dt) const {
  const double theta_n = theta(state_);
  const double omega_n = omega(state_);
  const Contact contact_n = contact(state_);
  // In contact, a moment that still pushes into the stop (or vanishes) keeps the leaflet there;
  // otherwise it is released: integrated from θ = bound, ω = 0 (the committed state).
  if ((contact_n == Contact::block_stop && moment >= 0.0) || (contact_n == Contact::max_stop && moment <= 0.0)) {
    StructureState state = make_state(t_new, theta_n, 0.0, contact_n);
    state.time_step = dt;
    return state;
  }

  const double inertia = params_.inertia;
  const bool bdf2 = second_order_step(dt);
  const double omega_old = bdf2 ? omega(previous_) : 0.0;  // ω^{n−1}
  const AffineAnswer answer = free_answer(dt);
  const double omega_new = answer.offset + answer.per_moment * moment;
  StructureState state = clamped(t_new, theta_update(omega_new, dt), omega_new);
  state.time_step = dt;
  // ω^{n+1} M = (E_s^{n+1} − E_s^n)/δt + history_power + D_struct with the unclamped ω^{n+1}
  // (docs/numerics.md, "Time schemes"); a clamp then removes its kinetic energy J ω²/2.
  //   mid-point: D_struct = J (ω^{n+1} − ω^n)²/(2δt), no history;
  //   BDF2: D_struct = J (ω^{n+1} − 2ω^n + ω^{n−1})²/(4δt), history energy E_h = J ((2ω − ω^n)² − ω²)/4.
  if (bdf2) {
    const double second_difference = omega_new - 2.0 * omega_n + omega_old;
    const double history_new = (2.0 * omega_new - omega_n) * (2.0 * omega_new - omega_n) - omega_new * omega_new;
    const double history_old = (2.0 * omega_n - omega_old) * (2.0 * omega_n - omega_old) - omega_n * omega_n;
    state.dissipation = inertia * second_difference * second_difference / (4.0 * dt);
    state.history_power = inertia * (history_new - history_old) / (4.0 * dt);
  } else {
    state.dissipation = inertia * (omega_new - omega_n) * (omega_new - omega_n) / (2.0 * dt);
  }
  state.load_power = omega_new * moment;
  if (contact(state) != Contact::none) state.clamp_energy_loss = 0.5 * inertia * omega_new * omega_new;
  return state;
}

StructureState RigidLeaflet::trial(const StructureLoad& load, double t_new, double dt) const {
  require(std::isfinite(dt) && dt > 0.0, "dt", dt, "must be positive and finite");
  require(std::isfinite(t_new), "t_new", t_new, "must be finite");
  if (params_.mode == MotionMode::fixed) {
    StructureState state = state_;
    state.time = t_new;
    return state;
  }
  if (params_.mode == MotionMode::prescribed) {
    StructureState state = prescribed_state(t_new);
    state.load_power = omega(state) * load.moment;
    return state;
  }
  require(std::isfinite(load.moment), "structure load.moment", load.moment, "must be finite");
  return free_trial(load.moment, t_new, dt);
}

StructureState RigidLeaflet::kinematic_state(const Eigen::VectorXd& interface_values, double t_new,
                                             double dt) const {
  require(interface_values.size() == 1, "valve interface_values.size()", static_cast<double>(interface_values.size()),
          "must be 1 (omega)");
  if (params_.mode != MotionMode::free) return trial(StructureLoad{}, t_new, dt);
  require(std::isfinite(dt) && dt > 0.0, "dt", dt, "must be positive and finite");
  const double omega_k = interface_values[0];
  require(std::isfinite(omega_k), "valve interface omega", omega_k, "must be finite");
  // θ^{n+1} from the step's scheme with ω^{n+1} = ω_k, held within the stops.
  return clamped(t_new, theta_update(omega_k, dt), omega_k);
}

void RigidLeaflet::commit(const StructureState& trial) {
  require(trial.positions.size() == 1 && trial.velocities.size() == 1 && trial.contacts.size() == 1,
          "valve committed state size", static_cast<double>(trial.positions.size()),
          "must be 1 (a state returned by RigidLeaflet::trial)");
  const Contact before = contact(state_);
  const Contact after = contact(trial);
  if (before != after) {
    if (before != Contact::none) contact_intervals_.back().end = trial.time;
    if (after != Contact::none) contact_intervals_.push_back({after, trial.time, ongoing_end, trial.clamp_energy_loss});
  }
  total_clamp_energy_loss_ += trial.clamp_energy_loss;
  previous_ = std::exchange(state_, trial);
  has_previous_ = true;
}

double RigidLeaflet::kinetic_energy(const StructureState& state) const {
  return 0.5 * params_.inertia * omega(state) * omega(state);
}

Point RigidLeaflet::tip(const StructureState& state) const {
  const double angle = theta(state);
  return params_.hinge + params_.length * Point(std::cos(angle), -std::sin(angle));
}

Vector2 RigidLeaflet::surface_velocity(const StructureState& state, const Point& x) const {
  // u_Σ(x) = ω e_z × (x − C), e_z × d = (−d_y, d_x).
  const Vector2 arm = x - params_.hinge;
  return omega(state) * Vector2(-arm.y(), arm.x());
}

std::vector<Point> RigidLeaflet::surface(const StructureState& state) const { return {params_.hinge, tip(state)}; }

namespace {

constexpr double rigid_leaflet_kind = 1.0;     // first value of a RigidLeaflet checkpoint
constexpr double rigid_leaflet_layout = 2.0;   // its layout version
constexpr std::size_t parameter_count = 9;
constexpr std::size_t state_count = 9;     // the committed state
constexpr std::size_t previous_count = 5;  // the state before it
constexpr std::size_t fixed_count = 2 + parameter_count + state_count + previous_count + 2;  // up to the interval count

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

Contact contact_of(double value, const char* what) {
  if (value == 0.0) return Contact::none;
  if (value == 1.0) return Contact::block_stop;
  if (value == 2.0) return Contact::max_stop;
  throw InvalidInput(std::string("valve checkpoint ") + what, to_text(value), "must be 0, 1 or 2");
}

}  // namespace

std::vector<double> RigidLeaflet::checkpoint_data() const {
  std::vector<double> d{rigid_leaflet_kind,
                        rigid_leaflet_layout,
                        params_.hinge.x(),
                        params_.hinge.y(),
                        params_.length,
                        params_.inertia,
                        params_.block_deg,
                        params_.max_deg,
                        static_cast<double>(static_cast<int>(params_.mode)),
                        params_.fixed_theta_deg,
                        static_cast<double>(static_cast<int>(params_.time_scheme)),
                        state_.time,
                        theta(state_),
                        omega(state_),
                        static_cast<double>(static_cast<int>(contact(state_))),
                        state_.clamp_energy_loss,
                        state_.dissipation,
                        state_.load_power,
                        state_.time_step,
                        state_.history_power,
                        has_previous_ ? 1.0 : 0.0,
                        previous_.time,
                        has_previous_ ? theta(previous_) : 0.0,
                        has_previous_ ? omega(previous_) : 0.0,
                        has_previous_ ? static_cast<double>(static_cast<int>(contact(previous_))) : 0.0,
                        total_clamp_energy_loss_,
                        static_cast<double>(contact_intervals_.size())};
  for (const ContactInterval& c : contact_intervals_)
    d.insert(d.end(), {static_cast<double>(static_cast<int>(c.stop)), c.begin, c.end, c.energy_loss});
  return d;
}

void RigidLeaflet::restore_checkpoint_data(std::span<const double> d) {
  if (d.size() < fixed_count || d[0] != rigid_leaflet_kind)
    throw InvalidInput("structure checkpoint", std::to_string(d.size()) + " values",
                       "not the state of a rigid leaflet");
  if (d[1] != rigid_leaflet_layout)
    throw InvalidInput("rigid leaflet checkpoint layout", to_text(d[1]),
                       "expected " + to_text(rigid_leaflet_layout));
  const char* names[parameter_count] = {"valve.hinge.x",   "valve.hinge.y", "valve.length",
                                        "valve.inertia",   "valve.block_deg", "valve.max_deg",
                                        "valve.mode",      "valve.fixed_theta_deg", "valve.time_scheme"};
  const double ours[parameter_count] = {params_.hinge.x(), params_.hinge.y(), params_.length,
                                        params_.inertia,   params_.block_deg, params_.max_deg,
                                        static_cast<double>(static_cast<int>(params_.mode)), params_.fixed_theta_deg,
                                        static_cast<double>(static_cast<int>(params_.time_scheme))};
  for (std::size_t k = 0; k < parameter_count; ++k)
    if (!same_bits(d[2 + k], ours[k]))
      throw InvalidInput(names[k], to_text(ours[k]),
                         "differs from the checkpoint's " + to_text(d[2 + k]) + " (a checkpoint of another valve)");
  const std::size_t s = 2 + parameter_count;     // the committed state
  const std::size_t b = s + state_count;          // the state before it
  const std::size_t e = b + previous_count;       // total clamp loss, interval count
  const double count = d[e + 1];
  if (!(count >= 0.0 && count == std::floor(count)) ||
      d.size() != fixed_count + 4 * static_cast<std::size_t>(count))
    throw InvalidInput("rigid leaflet checkpoint size", std::to_string(d.size()) + " values",
                       "does not match its " + to_text(count) + " contact intervals");
  std::vector<ContactInterval> intervals(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    const double* c = d.data() + fixed_count + 4 * k;
    intervals[k] = {contact_of(c[0], "contact interval stop"), c[1], c[2], c[3]};
  }
  StructureState state = make_state(d[s], d[s + 1], d[s + 2], contact_of(d[s + 3], "contact"));
  state.clamp_energy_loss = d[s + 4];
  state.dissipation = d[s + 5];
  state.load_power = d[s + 6];
  state.time_step = d[s + 7];
  state.history_power = d[s + 8];
  if (d[b] != 0.0 && d[b] != 1.0)
    throw InvalidInput("rigid leaflet checkpoint previous-state flag", to_text(d[b]), "must be 0 or 1");
  StructureState previous = make_state(d[b + 1], d[b + 2], d[b + 3], contact_of(d[b + 4], "previous contact"));
  state_ = std::move(state);
  previous_ = std::move(previous);
  has_previous_ = d[b] == 1.0;
  total_clamp_energy_loss_ = d[e];
  contact_intervals_ = std::move(intervals);
}

double RigidLeaflet::theta_deg(const StructureState& state) { return theta(state) / radians_per_degree; }

}  // namespace engine
