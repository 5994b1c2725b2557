#pragma once
// The fluid–structure coupling loop of one time step (SPEC: coupling acceleration), generic: it
// sees the interface unknowns ω (the rigid leaflet: one angular velocity) and the structure's
// answer ω̃ to the fluid load computed with them, never the fluid or the structure model.
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "engine/coupling/relaxation.hpp"

namespace engine {

struct CouplingParams {
  double relative_tolerance = 1e-6;  // ε_rel of |r_k| <= ε_rel |ω_k| + ε_abs
  double absolute_tolerance = 1e-8;  // ε_abs [rad/s]: stops the loop at ω = 0 (closed, at rest)
  int max_iterations = 50;           // evaluations of the fluid response
  enum class Acceleration { aitken, constant } acceleration = Acceleration::aitken;
  double constant_relaxation = 0.5;  // μ of Acceleration::constant
  AitkenParams aitken;               // of Acceleration::aitken
};

struct CouplingResult {
  int iterations = 0;                   // evaluations of the fluid response
  double final_residual = 0.0;          // |r| of the last evaluation
  std::vector<double> residual_history; // |r_0|, |r_1|, ...
  bool converged = false;               // always true on return: failure throws CouplingError
  Eigen::VectorXd interface_values;     // the converged iterate ω_k (the one the fluid last saw)
};

// ω_k -> ω̃: solve the fluid with the structure kinematics of ω_k, load the structure, return its
// trial interface unknowns (the caller keeps that fluid solution and that trial: on convergence
// they are the coupled pair to accept/commit).
using FluidResponse = std::function<Eigen::VectorXd(const Eigen::VectorXd& omega)>;
// Asked after each response: did the structure's contact state change since the previous one?
// If so, the acceleration is reset before the next update.
using ContactChanged = std::function<bool()>;

void validate(const CouplingParams& params);
// The acceleration CouplingParams selects (validated). Keep it across steps: Aitken may reuse μ.
std::unique_ptr<Relaxation> make_relaxation(const CouplingParams& params);

// Iterates ω_{k+1} = relaxation.next(ω_k, fluid_response(ω_k)) from `initial` (relaxation reset
// first) until |r_k| <= ε_rel |ω_k| + ε_abs, r_k = ω̃_{k+1} − ω_k. Throws CouplingError (with `time`,
// the residual history and the tolerances) after max_iterations or on a non-finite residual.
CouplingResult solve_fixed_point(double time, const Eigen::VectorXd& initial, const FluidResponse& fluid_response,
                                 Relaxation& relaxation, const CouplingParams& params,
                                 const ContactChanged& contact_changed = {});

}  // namespace engine
