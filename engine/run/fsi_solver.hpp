#pragma once
// One fluid–structure time step (SPEC §2): the fluid with the embedded surface's kinematic
// constraint, the structure, and the implicit coupling by fixed point with acceleration.
//   implicit:            for each iterate ω_k: surface at Σ^{n+1}(ω_k), constrained fluid solve,
//                        load M from the multipliers, structure trial ω̃ — until |ω̃ - ω_k| small.
//   geometry_explicit:   the surface is placed once per step at the extrapolated position; the
//                        fluid solution is then affine in ω (two solves), and the scalar equation
//                        J (ω - ω^n)/dt = M(ω) is solved exactly.
#include <memory>
#include <span>
#include <vector>

#include "engine/coupling/fixed_point.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/constrained_solver.hpp"
#include "engine/immersed/embedded_surface.hpp"
#include "engine/structure/structure.hpp"

namespace engine {

enum class CouplingScheme { implicit, geometry_explicit };

struct FsiParams {
  CouplingScheme scheme = CouplingScheme::implicit;
  CouplingParams coupling;
  double spacing_factor = 1.5;  // multiplier point spacing in local mesh sizes (SPEC §2)
  bool closed_surface = false;  // a closed polygon (obstacle) rather than an open leaflet
  Point moment_centre = Point(2.0, 1.0);  // the hinge C: moments are taken about it
  // The augmented (u, p, e, λ) system: bordered on the fluid block's factorisation, which follows
  // the fluid's refactorisation schedule (default), or factorised whole (constrained_solver.hpp).
  AugmentedSolve augmented_solve = AugmentedSolve::monolithic;
  // Monolithic only: factorise the augmented system at the first coupling iteration of every step
  // in which the surface moved (the later iterations, and the steps at rest on a stop, solve by
  // GMRES on the last factorisation; the fluid's refactorisation steps factorise anyway, or with
  // LinearSolverParams::refactorisation_cost the steps its rule chooses).
  // false: only on the fluid's refactorisation steps — measured slower, the surface moves ~0.1
  // cell per step and a 10-step-old factorisation needs 13.5 GMRES iterations per solve instead
  // of 2 (docs/performance.md).
  bool refactorise_every_step = true;
  // Geometry-explicit, while the leaflet moves and the structure answers the load affinely
  // (Structure::affine_answer): fluid and ω in one augmented solve bordered by ω
  // (ConstrainedSolver::solve_augmented_with_scalar) instead of two solves (u_Σ = 0, unit ω) and
  // the secant; the same step to the GMRES tolerance. A clamp at a stop falls back to the split.
  bool joint_velocity_solve = true;
  // The pressure across the surface: Heaviside enrichment of the cut triangles (default) or the
  // paper's continuous P1 pressure (PressureJump::none); rebuilt at every placement of the surface.
  EnrichmentParams enrichment;
};

// What one step did, for the time series.
struct FsiStepReport {
  int coupling_iterations = 0;
  int enriched_unknowns = 0;  // pressure enrichment of the accepted geometry
  std::vector<double> residual_history;
  StructureLoad load;         // on the structure, from the multipliers
  double surface_power = 0;   // λ . K~U: the fluid's constraint power (P_valve in its budget)
  double multiplier_conditioning = 0;
};

class FsiSolver {
 public:
  // Fluid, structure and mesh must outlive the solver. The multiplier points are sampled on the
  // structure's initial surface and keep their number.
  FsiSolver(FluidSolver& fluid, Structure& structure, const FsiParams& params);

  // Advances fluid and structure from t to t_new = t + dt. Throws CouplingError (no
  // convergence), EmbeddedSurfaceError (singular multipliers), Divergence (fluid blow-up).
  const FsiStepReport& step(double t_new, double dt);

  const FsiStepReport& report() const { return report_; }
  // The surface interpolation and multipliers of the last accepted step (snapshots, probes).
  const SurfaceInterpolation& interpolation() const { return interpolation_; }
  const Eigen::VectorXd& multipliers() const { return multipliers_; }
  const ConstrainedSolverCounts& linear_solver_counts() const { return constrained_.counts(); }
  // Wall time spent placing the surface (points, interpolation, conditioning, enrichment) [s].
  double placement_seconds() const { return placement_seconds_; }
  const FluidSolver& fluid() const { return fluid_; }
  const Structure& structure() const { return structure_; }
  const FsiParams& params() const { return params_; }

  // --- Checkpoint / restart (engine/run/checkpoint.hpp) ---
  // The coupling's own carry-over, beyond fluid and structure: the multiplier sampling (checked
  // on restore), the last accepted surface points and multipliers (interpolation(),
  // multipliers()), ω^{n-1} of the explicit extrapolation, the acceleration's state (Aitken's μ,
  // reused by the next step) and the last step's report. The augmented factorisation is not
  // saved (see request_refactorisation).
  std::vector<double> checkpoint_data() const;
  // Restores fluid, structure and coupling from their checkpoint_data. Throws InvalidInput if
  // any part does not match this solver (mesh size, structure parameters, number of multiplier
  // points, acceleration); the objects are then in an unspecified state (rebuild them).
  void restore_checkpoint_data(std::span<const double> fluid, std::span<const double> structure,
                               std::span<const double> coupling);
  // Drops the fluid's and the augmented system's factors: the next step factorises afresh (see
  // FluidSolver::request_refactorisation). With refactorise_every_step (the default) every step
  // factorises anyway; this also makes the symbolic analysis fresh at the next step.
  void request_refactorisation();

 private:
  struct Evaluation {  // the fluid and structure answer to one iterate
    SurfaceInterpolation interpolation;
    PressureEnrichment enrichment;
    ConstrainedSolution fluid;
    StructureState trial;
    StructureLoad load;
  };
  SurfaceInterpolation place_surface(const StructureState& kinematics);
  PressureEnrichment enrich(const StructureState& kinematics);
  Eigen::VectorXd surface_velocity(const StructureState& kinematics, const SurfaceInterpolation& k) const;
  StructureLoad load_of(const SurfaceInterpolation& k, const Eigen::VectorXd& multipliers) const;
  Evaluation evaluate(const Eigen::VectorXd& omega, double t_new, double dt, Refactorise refactorise);
  void step_implicit(double t_new, double dt, Refactorise refactorise);
  void step_geometry_explicit(double t_new, double dt, Refactorise refactorise);
  // The moment about the hinge as a row over the augmented unknowns (on the multipliers).
  Eigen::VectorXd moment_row(const SurfaceInterpolation& k, Eigen::Index unknowns) const;
  void accept(const Evaluation& e, double t_new);

  FluidSolver& fluid_;
  Structure& structure_;
  FsiParams params_;
  PointLocator locator_;
  SurfaceSampling sampling_;
  ConstrainedSolver constrained_;
  std::unique_ptr<Relaxation> relaxation_;
  SurfaceInterpolation interpolation_;
  Eigen::VectorXd multipliers_;
  Eigen::VectorXd previous_velocities_;  // ω^{n-1}, for the explicit extrapolation
  FsiStepReport report_;
  double placement_seconds_ = 0;
  // The refactorisation by need (LinearSolverParams::refactorise_above_iterations) and by cost
  // (refactorisation_cost): the steps solved on the current factorisation, the previous step's
  // GMRES iterations per solve and in all, those of every step on the factorisation, and the
  // counts they are measured against. request_refactorisation clears them, so that a run
  // restarted from a checkpoint follows the same schedule.
  long steps_on_factorisation_ = 0;
  double last_iterations_per_solve_ = 0;
  long last_step_iterations_ = 0;
  long iterations_on_factorisation_ = 0;
  long factorisations_seen_ = 0;
  Refactorise scheduled_refactorisation() const;
  void note_solver_use(const ConstrainedSolverCounts& before);
};

}  // namespace engine
