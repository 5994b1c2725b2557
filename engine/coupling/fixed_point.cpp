#include "engine/coupling/fixed_point.hpp"

#include <cmath>
#include <string>

#include "engine/common/errors.hpp"

namespace engine {

void validate(const CouplingParams& params) {
  require(params.relative_tolerance >= 0.0, "coupling.relative_tolerance", params.relative_tolerance,
          "must be non-negative");
  require(params.absolute_tolerance >= 0.0, "coupling.absolute_tolerance", params.absolute_tolerance,
          "must be non-negative");
  require(params.relative_tolerance + params.absolute_tolerance > 0.0, "coupling.absolute_tolerance",
          params.absolute_tolerance, "must be positive when coupling.relative_tolerance = 0");
  require(params.max_iterations >= 1, "coupling.max_iterations", params.max_iterations, "must be at least 1");
}

std::unique_ptr<Relaxation> make_relaxation(const CouplingParams& params) {
  validate(params);
  if (params.acceleration == CouplingParams::Acceleration::constant)
    return std::make_unique<ConstantRelaxation>(params.constant_relaxation);
  return std::make_unique<AitkenRelaxation>(params.aitken);
}

CouplingResult solve_fixed_point(double time, const Eigen::VectorXd& initial, const FluidResponse& fluid_response,
                                 Relaxation& relaxation, const CouplingParams& params,
                                 const ContactChanged& contact_changed) {
  validate(params);
  relaxation.reset();
  CouplingResult result;
  Eigen::VectorXd omega = initial;
  for (int k = 0; k < params.max_iterations; ++k) {
    const Eigen::VectorXd omega_tilde = fluid_response(omega);
    require(omega_tilde.size() == omega.size(), "fluid_response size", static_cast<double>(omega_tilde.size()),
            "must equal the interface size " + std::to_string(omega.size()));
    const double residual = (omega_tilde - omega).norm();
    result.residual_history.push_back(residual);
    result.iterations = k + 1;
    result.final_residual = residual;
    if (!std::isfinite(residual)) break;
    // SPEC stopping test |r_k| <= ε_rel |ω_k| + ε_abs.
    if (residual <= params.relative_tolerance * omega.norm() + params.absolute_tolerance) {
      result.converged = true;
      result.interface_values = omega;
      return result;
    }
    if (contact_changed && contact_changed()) relaxation.reset();
    omega = relaxation.next(omega, omega_tilde);
  }
  throw CouplingError(time, result.residual_history, params.relative_tolerance, params.absolute_tolerance);
}

}  // namespace engine
