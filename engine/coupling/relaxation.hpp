#pragma once
// Acceleration of the fluid–structure fixed point (SPEC: coupling acceleration), in the narrow
// form of preCICE's Acceleration: from the iterate ω_k and the structure's answer ω̃_{k+1} to the
// next iterate ω_{k+1}. It knows interface unknowns and residuals only, never the fluid or the
// structure model. Vectors (Eigen::VectorXd) so that several leaflets fit; the rigid leaflet has size 1.
#include <Eigen/Core>

namespace engine {

class Relaxation {
 public:
  virtual ~Relaxation() = default;
  // Forgets the history of the iterations: call at the start of a time step and when the
  // contact state changes (the residual map has a kink there, a secant across it is meaningless).
  virtual void reset() = 0;
  // ω_{k+1} from ω_k and ω̃_{k+1}, the residual being r_k = ω̃_{k+1} − ω_k.
  virtual Eigen::VectorXd next(const Eigen::VectorXd& omega, const Eigen::VectorXd& omega_tilde) = 0;
  // The scalar case (interface size 1).
  double next(double omega, double omega_tilde);
  // μ of the last update (before the first one: the μ the next update will use).
  virtual double relaxation() const = 0;
};

inline double Relaxation::next(double omega, double omega_tilde) {
  return next(Eigen::VectorXd::Constant(1, omega), Eigen::VectorXd::Constant(1, omega_tilde))[0];
}

// ω_{k+1} = ω_k + μ r_k with a fixed μ in (0, 1] (the reference for comparisons).
class ConstantRelaxation final : public Relaxation {
 public:
  explicit ConstantRelaxation(double relaxation);  // throws InvalidInput outside (0, 1]
  using Relaxation::next;
  void reset() override {}
  Eigen::VectorXd next(const Eigen::VectorXd& omega, const Eigen::VectorXd& omega_tilde) override;
  double relaxation() const override { return relaxation_; }

 private:
  double relaxation_;
};

struct AitkenParams {
  double initial_relaxation = 0.5;  // μ_0 of the first step (and of every step without reuse)
  // Start each step from the last μ of the previous one instead of initial_relaxation: the
  // added-mass ratio changes slowly, so the previous secant slope is usually the right one.
  bool reuse_previous_relaxation = true;
  // Clipping range of μ. The leaflet's residual map has slope a − 1 with a = −(added inertia)/J < 0,
  // so the ideal μ = 1/(1 − a) lies in (0, 1): μ > 1 is never needed, and an overshooting secant
  // (noisy residuals, a contact change) is Aitken's typical failure, hence μ_max = 1 (then at worst
  // plain iteration). μ_min = 0.05 is exact down to a = −19 (added inertia 19 J) and still
  // contracts (|1 − μ (1 − a)| < 1) down to a = −39, while a μ collapsing towards 0 would stall.
  double min_relaxation = 0.05;
  double max_relaxation = 1.0;
};

// The storable state of AitkenRelaxation (a checkpoint of the coupling).
struct AitkenState {
  double relaxation = 0.5;            // μ_{k−1}
  Eigen::VectorXd previous_residual;  // r_{k−1}; empty right after a reset
};

// Irons–Tuck / Küttler–Wall: μ_k = −μ_{k−1} r_{k−1}·(r_k − r_{k−1}) / |r_k − r_{k−1}|², clipped to
// [min_relaxation, max_relaxation]; ω_{k+1} = ω_k + μ_k r_k. On a linear residual this is the secant
// method: the second update lands on the fixed point.
class AitkenRelaxation final : public Relaxation {
 public:
  explicit AitkenRelaxation(const AitkenParams& params = {});  // validates
  using Relaxation::next;
  void reset() override;
  Eigen::VectorXd next(const Eigen::VectorXd& omega, const Eigen::VectorXd& omega_tilde) override;
  double relaxation() const override { return state_.relaxation; }

  const AitkenParams& params() const { return params_; }
  const AitkenState& state() const { return state_; }
  void restore(const AitkenState& state);  // throws InvalidInput if μ is outside the clipping range

 private:
  double clip(double relaxation) const;

  AitkenParams params_;
  AitkenState state_;
};

void validate(const AitkenParams& params);

}  // namespace engine
