#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "engine/common/errors.hpp"
#include "engine/coupling/relaxation.hpp"

namespace engine {

void validate(const AitkenParams& params) {
  require(params.min_relaxation > 0.0, "coupling.aitken.min_relaxation", params.min_relaxation, "must be positive");
  require(std::isfinite(params.max_relaxation) && params.max_relaxation >= params.min_relaxation,
          "coupling.aitken.max_relaxation", params.max_relaxation,
          "must be finite and at least coupling.aitken.min_relaxation = " + to_text(params.min_relaxation));
  require(params.initial_relaxation >= params.min_relaxation && params.initial_relaxation <= params.max_relaxation,
          "coupling.aitken.initial_relaxation", params.initial_relaxation,
          "must lie in [" + to_text(params.min_relaxation) + ", " + to_text(params.max_relaxation) + "]");
}

AitkenRelaxation::AitkenRelaxation(const AitkenParams& params) : params_(params) {
  validate(params_);
  state_.relaxation = params_.initial_relaxation;
}

double AitkenRelaxation::clip(double relaxation) const {
  return std::clamp(relaxation, params_.min_relaxation, params_.max_relaxation);
}

void AitkenRelaxation::reset() {
  state_.previous_residual.resize(0);
  if (!params_.reuse_previous_relaxation) state_.relaxation = params_.initial_relaxation;
}

Eigen::VectorXd AitkenRelaxation::next(const Eigen::VectorXd& omega, const Eigen::VectorXd& omega_tilde) {
  require(omega_tilde.size() == omega.size(), "omega_tilde.size()", static_cast<double>(omega_tilde.size()),
          "must equal omega.size() = " + std::to_string(omega.size()));
  Eigen::VectorXd residual = omega_tilde - omega;
  if (state_.previous_residual.size() == residual.size()) {
    const Eigen::VectorXd change = residual - state_.previous_residual;
    const double change_squared = change.squaredNorm();
    // Equal residuals give no slope information: keep μ.
    if (change_squared > 0.0)
      state_.relaxation = clip(-state_.relaxation * state_.previous_residual.dot(change) / change_squared);
  }
  Eigen::VectorXd next_omega = omega + state_.relaxation * residual;
  state_.previous_residual = std::move(residual);
  return next_omega;
}

void AitkenRelaxation::restore(const AitkenState& state) {
  require(state.relaxation >= params_.min_relaxation && state.relaxation <= params_.max_relaxation,
          "aitken state relaxation", state.relaxation,
          "must lie in [" + to_text(params_.min_relaxation) + ", " + to_text(params_.max_relaxation) + "]");
  state_ = state;
}

}  // namespace engine
