#include <string>

#include "engine/common/errors.hpp"
#include "engine/coupling/relaxation.hpp"

namespace engine {

ConstantRelaxation::ConstantRelaxation(double relaxation) : relaxation_(relaxation) {
  require(relaxation > 0.0 && relaxation <= 1.0, "coupling.constant_relaxation", relaxation, "must lie in (0, 1]");
}

Eigen::VectorXd ConstantRelaxation::next(const Eigen::VectorXd& omega, const Eigen::VectorXd& omega_tilde) {
  require(omega_tilde.size() == omega.size(), "omega_tilde.size()", static_cast<double>(omega_tilde.size()),
          "must equal omega.size() = " + std::to_string(omega.size()));
  return omega + relaxation_ * (omega_tilde - omega);
}

}  // namespace engine
