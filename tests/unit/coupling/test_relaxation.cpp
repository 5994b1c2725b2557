// The accelerations of the coupling fixed point (SPEC: coupling acceleration) on linear maps
// ω̃ = a ω + b, whose residual r(ω) = (a − 1) ω + b makes every update predictable: the values
// below are exact up to round-off (1e-14 on O(1) numbers).
#include <gtest/gtest.h>

#include <string>

#include "engine/common/errors.hpp"
#include "engine/coupling/relaxation.hpp"

using namespace engine;

namespace {

struct LinearMap {
  double a;
  double b;
  double operator()(double omega) const { return a * omega + b; }
  double fixed_point() const { return b / (1.0 - a); }
};

}  // namespace

TEST(AitkenRelaxation, FirstUpdateUsesTheInitialRelaxation) {
  AitkenRelaxation aitken;
  EXPECT_EQ(aitken.relaxation(), 0.5);
  EXPECT_EQ(aitken.next(1.0, 3.0), 2.0);  // 1 + 0.5 (3 − 1)
  EXPECT_EQ(aitken.relaxation(), 0.5);
}

// The secant on a linear residual: μ_1 = 1/(1 − a) and ω_2 is the fixed point (a = −3: plain
// iteration diverges, μ_1 = 0.25).
TEST(AitkenRelaxation, SecondUpdateIsTheExactSecantStepOnALinearMap) {
  for (const double a : {-3.0, -10.0, -0.5, 0.0}) {
    const LinearMap map{a, 2.0};
    AitkenRelaxation aitken;
    double omega = 0.0;
    omega = aitken.next(omega, map(omega));
    omega = aitken.next(omega, map(omega));
    EXPECT_NEAR(aitken.relaxation(), 1.0 / (1.0 - a), 1e-14) << "a = " << a;
    EXPECT_NEAR(omega, map.fixed_point(), 1e-14) << "a = " << a;
  }
}

// μ is clipped to [min, max]: a = 0.5 wants μ = 2 (> 1), a = −40 wants 1/41 (< 0.05).
TEST(AitkenRelaxation, RelaxationIsClippedToTheRange) {
  for (const auto& [a, expected] : {std::pair{0.5, 1.0}, std::pair{-40.0, 0.05}}) {
    const LinearMap map{a, 1.0};
    AitkenRelaxation aitken;
    double omega = 0.0;
    omega = aitken.next(omega, map(omega));
    aitken.next(omega, map(omega));
    EXPECT_EQ(aitken.relaxation(), expected) << "a = " << a;
  }
  AitkenParams params;
  params.min_relaxation = 0.1;
  params.max_relaxation = 0.2;
  params.initial_relaxation = 0.15;
  AitkenRelaxation narrow(params);
  const LinearMap map{-0.5, 1.0};  // wants 2/3
  double omega = narrow.next(0.0, map(0.0));
  narrow.next(omega, map(omega));
  EXPECT_EQ(narrow.relaxation(), 0.2);
}

// Equal successive residuals carry no slope: μ is kept (no division by zero).
TEST(AitkenRelaxation, EqualResidualsKeepTheRelaxation) {
  AitkenRelaxation aitken;
  double omega = aitken.next(0.0, 1.0);  // r = 1
  omega = aitken.next(omega, omega + 1.0);  // r = 1 again
  EXPECT_EQ(aitken.relaxation(), 0.5);
  EXPECT_EQ(omega, 1.0);
}

// reset() drops the secant history; μ restarts from μ_0 unless the previous μ is reused.
TEST(AitkenRelaxation, ResetForgetsTheHistoryAndOptionallyTheRelaxation) {
  const LinearMap map{-3.0, 2.0};
  for (const bool reuse : {true, false}) {
    AitkenParams params;
    params.reuse_previous_relaxation = reuse;
    AitkenRelaxation aitken(params);
    double omega = aitken.next(0.0, map(0.0));
    aitken.next(omega, map(omega));
    ASSERT_EQ(aitken.relaxation(), 0.25);
    aitken.reset();
    EXPECT_EQ(aitken.state().previous_residual.size(), 0);
    const double expected_relaxation = reuse ? 0.25 : 0.5;
    EXPECT_EQ(aitken.relaxation(), expected_relaxation);
    // The first update after a reset is plain relaxation with that μ, no secant.
    EXPECT_EQ(aitken.next(0.0, map(0.0)), expected_relaxation * 2.0);
    EXPECT_EQ(aitken.relaxation(), expected_relaxation);
  }
}

// The state is plain data: a restored copy continues bit for bit like the original.
TEST(AitkenRelaxation, StateCanBeStoredAndRestored) {
  const LinearMap map{-2.0, 1.0};
  AitkenRelaxation original;
  double omega = original.next(0.3, map(0.3));
  const AitkenState checkpoint = original.state();
  const double continued = original.next(omega, map(omega));

  AitkenRelaxation restored;
  restored.restore(checkpoint);
  EXPECT_EQ(restored.next(omega, map(omega)), continued);
  EXPECT_EQ(restored.relaxation(), original.relaxation());

  AitkenState bad = checkpoint;
  bad.relaxation = 3.0;
  EXPECT_THROW(restored.restore(bad), InvalidInput);
}

// Vector form: for an isotropic linear map (A = a I) the secant is exact in every component.
TEST(AitkenRelaxation, VectorUpdateIsExactForAnIsotropicLinearMap) {
  const double a = -3.0;
  const Eigen::Vector2d b(1.0, -2.0);
  const auto map = [&](const Eigen::VectorXd& omega) -> Eigen::VectorXd { return a * omega + b; };
  AitkenRelaxation aitken;
  Eigen::VectorXd omega = Eigen::VectorXd::Zero(2);
  omega = aitken.next(omega, map(omega));
  omega = aitken.next(omega, map(omega));
  EXPECT_NEAR((omega - b / (1.0 - a)).norm(), 0.0, 1e-14);
  EXPECT_THROW(aitken.next(omega, Eigen::VectorXd::Zero(3)), InvalidInput);
}

TEST(AitkenRelaxation, BadParametersAreRejectedByName) {
  AitkenParams params;
  params.initial_relaxation = 1.5;
  try {
    AitkenRelaxation aitken(params);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("coupling.aitken.initial_relaxation = 1.5"), std::string::npos) << e.what();
  }
  params = AitkenParams{};
  params.min_relaxation = 0.0;
  EXPECT_THROW(AitkenRelaxation{params}, InvalidInput);
}

TEST(ConstantRelaxation, UpdateIsOmegaPlusMuTimesResidual) {
  ConstantRelaxation relaxation(0.25);
  EXPECT_EQ(relaxation.next(1.0, 5.0), 2.0);
  relaxation.reset();
  EXPECT_EQ(relaxation.relaxation(), 0.25);
  EXPECT_EQ(relaxation.next(2.0, 6.0), 3.0);
  try {
    ConstantRelaxation bad(1.5);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("coupling.constant_relaxation = 1.5"), std::string::npos) << e.what();
  }
}
