#pragma once
// The structure side of the fluid–structure coupling (SPEC: structure, stops, energy), seen by the
// coupling loop only through its interface unknowns (the rigid leaflet: ω) and by the fluid only
// through the surface geometry and the surface velocity u_Σ(x).
#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "engine/mesh/mesh.hpp"  // engine::Point

namespace engine {

using Vector2 = Eigen::Vector2d;

// The fluid load on the structure, per unit depth.
struct StructureLoad {
  double moment = 0.0;               // counter-clockwise z-moment about the hinge [dyn cm/cm]
  Vector2 force = Vector2::Zero();   // resultant force [dyn/cm] (a hinged rigid leaflet ignores it)
};

// Where a stop-limited coordinate sits. block_stop: the opening stop (rigid leaflet θ = θ_block);
// max_stop: the closing stop (θ = θ_max).
enum class Contact { none, block_stop, max_stop };

// The trial's interface velocity as an affine function of the load's moment where it is one (a
// free rotation off its stops, before any clamp): ω^{n+1} = offset + per_moment · M^{n+1}.
struct AffineAnswer {
  double offset = 0.0;      // [rad/s]
  double per_moment = 0.0;  // [rad/s per dyn cm/cm]
};

// A state of the structure at one time: the committed state, the trial answer to a load, or the
// kinematic state the fluid sees for a coupling iterate. Plain data, copyable (checkpoints).
struct StructureState {
  double time = 0.0;                 // [s]
  Eigen::VectorXd positions;         // generalised coordinates (rigid leaflet: θ [rad], clockwise)
  Eigen::VectorXd velocities;        // the interface unknowns (rigid leaflet: ω [rad/s], counter-clockwise)
  std::vector<Contact> contacts;     // one per stop-limited coordinate
  // Of the step that produced this state (zero for initial and kinematic states). They close the
  // structure energy identity
  //   load_power = (E_s^{n+1} - E_s^n)/δt + history_power + dissipation + clamp_energy_loss/δt.
  double time_step = 0.0;            // δt of that step [s] (a second-order step needs the same δt twice)
  double clamp_energy_loss = 0.0;    // kinetic energy removed by the stops [erg/cm]
  double dissipation = 0.0;          // numerical dissipation D_struct of the time scheme [erg/(cm s)]
  double history_power = 0.0;        // (E_h^{n+1} - E_h^n)/δt, the BDF2 history energy's rate (0: Euler step)
  double load_power = 0.0;           // P_valve = ω M, ω of the unclamped update [erg/(cm s)]
};

class Structure {
 public:
  virtual ~Structure() = default;

  // Number of interface unknowns (1 for a rigid rotation: ω).
  virtual int interface_size() const = 0;
  // False when the motion is imposed (fixed, prescribed): trial() ignores the load, so one fluid
  // solve with the trial's kinematics is the coupled answer and no iterations are needed.
  virtual bool responds_to_load() const = 0;

  // The committed state at the end of the last accepted step.
  virtual const StructureState& state() const = 0;
  // The state at t_new that the fluid sees for the coupling iterate `interface_values` (positions
  // by the structure's time scheme from the committed state, stops enforced). Pure.
  virtual StructureState kinematic_state(const Eigen::VectorXd& interface_values, double t_new, double dt) const = 0;
  // The structure's answer at t_new = state().time + dt to `load`, from the committed state, without
  // committing. Pure: a function of (committed state, load, dt) only.
  virtual StructureState trial(const StructureLoad& load, double t_new, double dt) const = 0;
  // trial()'s velocity as an affine function of the moment, if it is one for this step from the
  // committed state (a clamp may still follow: compare with trial() before trusting it). Lets the
  // geometry-explicit coupling solve the fluid and ω in one linear system. Default: none.
  virtual std::optional<AffineAnswer> affine_answer(double /*t_new*/, double /*dt*/) const { return std::nullopt; }
  // Accepts a state returned by trial() as the new committed state (the step is over).
  virtual void commit(const StructureState& trial) = 0;

  // Kinetic energy E_s of a state [erg/cm].
  virtual double kinetic_energy(const StructureState& state) const = 0;
  // Velocity u_Σ(x) of the surface point x in `state` [cm/s].
  virtual Vector2 surface_velocity(const StructureState& state, const Point& x) const = 0;
  // The surface in `state` as a polyline (the rigid leaflet: hinge, tip).
  virtual std::vector<Point> surface(const StructureState& state) const = 0;

  // Checkpoint (engine/run/checkpoint.hpp): the committed state and every history the next steps
  // or the diagnostics read (contact intervals, accumulated losses), plus what identifies the
  // structure (kind, parameters), as doubles copied bit for bit. Only the same class reads it.
  virtual std::vector<double> checkpoint_data() const = 0;
  // Inverse of checkpoint_data. Throws InvalidInput, changing nothing, if the data are not of
  // this kind of structure or were saved with other parameters.
  virtual void restore_checkpoint_data(std::span<const double> data) = 0;
};

}  // namespace engine
