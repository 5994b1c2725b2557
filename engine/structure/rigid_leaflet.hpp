#pragma once
// The rigid leaflet of SPEC: a segment of length L hinged at C on the wall, tip = C + L (cos θ, −sin θ).
// θ is clockwise (90° = perpendicular to the wall, most closed; smaller θ = open), ω = −θ̇ is
// counter-clockwise, and positive moments M open the valve (ω grows, θ decreases).
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "engine/common/time_scheme.hpp"
#include "engine/structure/structure.hpp"

namespace engine {

enum class MotionMode {
  free,        // J ω̇ = M with the stops (RigidLeafletParams::time_scheme)
  fixed,       // θ = fixed_theta_deg, ω = 0; loads ignored
  prescribed,  // θ = prescribed_theta_deg(t); loads ignored
};

struct RigidLeafletParams {
  Point hinge = Point(2.0, 1.0);  // C, on the wall [cm]
  double length = 0.8;            // L [cm]
  double inertia = 0.51;          // J, moment of inertia about C per unit depth [g cm^2/cm]
  // Stops (free mode): θ in [block_deg, max_deg]. block_deg has no default: it is the study's
  // parameter (10°, 20°, 45°) and must be chosen.
  double block_deg = std::numeric_limits<double>::quiet_NaN();
  double max_deg = 90.0;
  double theta0_deg = 90.0;       // initial θ (free mode)
  double omega0 = 0.0;            // initial ω [rad/s] (free mode)
  double initial_time = 0.0;      // time of the initial state [s]
  MotionMode mode = MotionMode::free;
  // Free mode: euler is the mid-point scheme J (ω^{n+1} − ω^n)/δt = M^{n+1}, (θ^{n+1} − θ^n)/δt =
  // −(ω^{n+1} + ω^n)/2; bdf2 is J (3ω^{n+1} − 4ω^n + ω^{n−1})/(2δt) = M^{n+1}, (3θ^{n+1} − 4θ^n +
  // θ^{n−1})/(2δt) = −ω^{n+1}, taken when the committed state is free and came from a step of the same δt.
  TimeScheme time_scheme = TimeScheme::euler;
  std::function<double(double t)> prescribed_theta_deg;  // θ(t) [deg] (prescribed mode)
  double fixed_theta_deg = std::numeric_limits<double>::quiet_NaN();  // (fixed mode)
};

// Throws InvalidInput naming the parameter ("valve.<field>") and its value.
void validate(const RigidLeafletParams& params);

// One stay at a stop: from the step whose update was clamped to the step that released it.
struct ContactInterval {
  Contact stop = Contact::none;
  double begin = 0.0;                                    // [s]
  double end = std::numeric_limits<double>::quiet_NaN(); // [s]; NaN while the contact lasts
  double energy_loss = 0.0;                              // J ω²/2 removed by the clamp [erg/cm]
  bool ongoing() const { return std::isnan(end); }
};

class RigidLeaflet final : public Structure {
 public:
  explicit RigidLeaflet(RigidLeafletParams params);  // validates

  int interface_size() const override { return 1; }
  bool responds_to_load() const override { return params_.mode == MotionMode::free; }
  const StructureState& state() const override { return state_; }
  StructureState kinematic_state(const Eigen::VectorXd& interface_values, double t_new, double dt) const override;
  StructureState trial(const StructureLoad& load, double t_new, double dt) const override;
  std::optional<AffineAnswer> affine_answer(double t_new, double dt) const override;  // free, off the stops
  void commit(const StructureState& trial) override;
  double kinetic_energy(const StructureState& state) const override;
  Vector2 surface_velocity(const StructureState& state, const Point& x) const override;
  std::vector<Point> surface(const StructureState& state) const override;  // {C, tip}
  // Layout 2: kind tag, layout version, the parameters that define the case (hinge x, y, length,
  // inertia, block_deg, max_deg, mode, fixed_theta_deg, time_scheme: compared bit for bit on
  // restore), the committed state (time, θ, ω, contact, clamp_energy_loss, dissipation, load_power,
  // time_step, history_power), the state before it (present 0/1, time, θ, ω, contact), the total
  // clamp loss, the number of contact intervals and 4 values per interval (stop, begin, end,
  // energy_loss).
  std::vector<double> checkpoint_data() const override;
  void restore_checkpoint_data(std::span<const double> data) override;

  const RigidLeafletParams& params() const { return params_; }
  Point tip(const StructureState& state) const;
  // Contact stays in order, the last one possibly ongoing.
  const std::vector<ContactInterval>& contact_intervals() const { return contact_intervals_; }
  // Sum of the clamp losses of the committed steps [erg/cm].
  double total_clamp_energy_loss() const { return total_clamp_energy_loss_; }

  // Typed views of a state of this leaflet.
  static double theta(const StructureState& state) { return state.positions[0]; }  // [rad]
  static double theta_deg(const StructureState& state);
  static double omega(const StructureState& state) { return state.velocities[0]; }  // [rad/s]
  static Contact contact(const StructureState& state) { return state.contacts[0]; }

 private:
  StructureState make_state(double time, double theta, double omega, Contact contact) const;
  StructureState prescribed_state(double time) const;
  StructureState free_trial(double moment, double t_new, double dt) const;
  AffineAnswer free_answer(double dt) const;  // free_trial's ω^{n+1} off the stops, before a clamp
  // Whether a free step of δt from the committed state is a BDF2 step (else the mid-point scheme).
  bool second_order_step(double dt) const;
  // θ^{n+1} for ω^{n+1} by the step's scheme, before the stops.
  double theta_update(double omega_new, double dt) const;
  // θ clamped to [θ_block, θ_max] (ω = 0 at a stop), SPEC stops.
  StructureState clamped(double time, double theta, double omega) const;

  RigidLeafletParams params_;
  double theta_block_;  // [rad]
  double theta_max_;    // [rad]
  StructureState state_;
  StructureState previous_;     // the committed state before state_ (BDF2's second level)
  bool has_previous_ = false;
  std::vector<ContactInterval> contact_intervals_;
  double total_clamp_energy_loss_ = 0.0;
};

}  // namespace engine
