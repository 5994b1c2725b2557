// The generic coupling loop (SPEC: coupling acceleration): iteration counts on linear maps
// ω̃ = a ω + b (exact predictions), CouplingError on failure, the absolute tolerance at ω = 0,
// resets on contact changes, μ reuse across steps, and a rigid leaflet coupled to a model fluid
// whose only effect is an added inertia (the added-mass instability of plain iteration).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/coupling/fixed_point.hpp"
#include "engine/structure/rigid_leaflet.hpp"

using namespace engine;

namespace {

Eigen::VectorXd scalar(double value) { return Eigen::VectorXd::Constant(1, value); }

FluidResponse linear_map(double a, double b) {
  return [=](const Eigen::VectorXd& omega) -> Eigen::VectorXd { return scalar(a * omega[0] + b); };
}

// Counts resets, otherwise plain relaxation with μ = 0.5.
class CountingRelaxation final : public Relaxation {
 public:
  using Relaxation::next;
  void reset() override { ++resets; }
  Eigen::VectorXd next(const Eigen::VectorXd& omega, const Eigen::VectorXd& omega_tilde) override {
    return omega + 0.5 * (omega_tilde - omega);
  }
  double relaxation() const override { return 0.5; }
  int resets = 0;
};

}  // namespace

// The secant is exact after two updates: the third evaluation of the response has a zero
// residual, so the loop stops at exactly 3 evaluations for any a < 1 whose μ = 1/(1 − a) is
// inside the clipping range, including a = −3 (plain iteration diverges by a factor 3).
TEST(FixedPointCoupling, AitkenConvergesInThreeEvaluationsOnLinearMaps) {
  for (const double a : {-3.0, -10.0, -0.5, 0.0}) {
    const double b = 1.0;
    AitkenRelaxation aitken;
    const CouplingResult result = solve_fixed_point(0.0, scalar(0.0), linear_map(a, b), aitken, CouplingParams{});
    EXPECT_TRUE(result.converged);
    EXPECT_EQ(result.iterations, 3) << "a = " << a;
    ASSERT_EQ(result.residual_history.size(), 3u);
    EXPECT_LT(result.final_residual, 1e-14);
    EXPECT_NEAR(result.interface_values[0], b / (1.0 - a), 1e-14) << "a = " << a;
  }
}

// Constant μ: r_{k+1} = (1 + μ (a − 1)) r_k, here a = −3, μ = 0.2: rate 0.2. From ω_0 = 0 with b = 2,
// |r_0| = 2 and the test |r_k| <= 1e-6 |ω_k| + 1e-8 (|ω_k| -> 0.5) first holds at k = 10:
// 11 evaluations. Ratios hold to 1e-9 while |r| > 1e-5 (round-off 1e-16 / 1e-5 relative).
TEST(FixedPointCoupling, ConstantRelaxationConvergesAtThePredictedRate) {
  const double a = -3.0;
  const double mu = 0.2;
  const double rate = 1.0 + mu * (a - 1.0);
  ConstantRelaxation relaxation(mu);
  const CouplingResult result = solve_fixed_point(0.0, scalar(0.0), linear_map(a, 2.0), relaxation, CouplingParams{});
  EXPECT_EQ(result.iterations, 11);
  const auto& history = result.residual_history;
  for (std::size_t k = 1; k < history.size() && history[k] > 1e-5; ++k)
    EXPECT_NEAR(history[k] / history[k - 1], std::abs(rate), 1e-9) << "k = " << k;
  EXPECT_NEAR(result.interface_values[0], 0.5, 1e-6);
}

// Plain iteration (μ = 1) on a = −3 diverges: CouplingError after max_iterations, carrying the time
// and the history (each residual 3 times the previous one).
TEST(FixedPointCoupling, DivergingIterationThrowsCouplingErrorWithTheHistory) {
  CouplingParams params;
  params.max_iterations = 8;
  ConstantRelaxation plain(1.0);
  try {
    solve_fixed_point(0.25, scalar(0.0), linear_map(-3.0, 1.0), plain, params);
    FAIL() << "no exception";
  } catch (const CouplingError& e) {
    EXPECT_EQ(e.time(), 0.25);
    ASSERT_EQ(e.residual_history().size(), 8u);
    for (std::size_t k = 1; k < 8; ++k)
      EXPECT_NEAR(e.residual_history()[k] / e.residual_history()[k - 1], 3.0, 1e-12);
    const std::string message = e.what();
    for (const char* fragment : {"t = 0.25", "8 iterations", "1e-06", "1e-08", "residuals: 1 3 9"})
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

// Too few iterations for Aitken (needs 3) and a NaN response both throw.
TEST(FixedPointCoupling, TooFewIterationsOrANaNResponseThrow) {
  CouplingParams params;
  params.max_iterations = 2;
  AitkenRelaxation aitken;
  EXPECT_THROW(solve_fixed_point(0.0, scalar(0.0), linear_map(-3.0, 1.0), aitken, params), CouplingError);
  const FluidResponse nan_response = [](const Eigen::VectorXd&) {
    return scalar(std::numeric_limits<double>::quiet_NaN());
  };
  try {
    solve_fixed_point(0.5, scalar(0.0), nan_response, aitken, CouplingParams{});
    FAIL() << "no exception";
  } catch (const CouplingError& e) {
    EXPECT_EQ(e.residual_history().size(), 1u);  // stops at once
  }
}

// Fixed point ω = 0 (ω̃ = −3 ω), constant μ = 0.2: |r_k| = 4 |ω_k| = 4 (0.2)^k never meets the
// relative test; the absolute one (1e-8) first holds at k = 13 (4 · 0.2^13 = 3.3e-9): 14
// evaluations. Without it the loop cannot stop.
TEST(FixedPointCoupling, AbsoluteToleranceStopsAtZero) {
  ConstantRelaxation relaxation(0.2);
  const CouplingResult result =
      solve_fixed_point(0.0, scalar(1.0), linear_map(-3.0, 0.0), relaxation, CouplingParams{});
  EXPECT_EQ(result.iterations, 14);
  EXPECT_LE(result.final_residual, 1e-8);
  CouplingParams relative_only;
  relative_only.absolute_tolerance = 0.0;
  EXPECT_THROW(solve_fixed_point(0.0, scalar(1.0), linear_map(-3.0, 0.0), relaxation, relative_only), CouplingError);
}

// The loop resets the acceleration at its start and after each response that changed the contact.
TEST(FixedPointCoupling, ContactChangeResetsTheAcceleration) {
  CountingRelaxation relaxation;
  int evaluations = 0;
  const ContactChanged changed_on_second = [&] { return evaluations == 2; };
  const FluidResponse response = [&](const Eigen::VectorXd& omega) {
    ++evaluations;
    return scalar(0.5 * omega[0] + 1.0);
  };
  solve_fixed_point(0.0, scalar(0.0), response, relaxation, CouplingParams{}, changed_on_second);
  EXPECT_GT(evaluations, 2);
  EXPECT_EQ(relaxation.resets, 2);
}

// With the previous μ reused, the next step on the same map starts from the exact secant μ and
// converges in 2 evaluations; without reuse it needs 3 again.
TEST(FixedPointCoupling, AitkenReusesThePreviousStepsRelaxation) {
  for (const bool reuse : {true, false}) {
    CouplingParams params;
    params.aitken.reuse_previous_relaxation = reuse;
    const std::unique_ptr<Relaxation> aitken = make_relaxation(params);
    const CouplingResult first = solve_fixed_point(0.0, scalar(0.0), linear_map(-3.0, 1.0), *aitken, params);
    EXPECT_EQ(first.iterations, 3);
    const CouplingResult second = solve_fixed_point(0.1, scalar(1.0), linear_map(-3.0, 2.0), *aitken, params);
    EXPECT_EQ(second.iterations, reuse ? 2 : 3) << "reuse = " << reuse;
    EXPECT_NEAR(second.interface_values[0], 0.5, 1e-14);
  }
}

TEST(FixedPointCoupling, BadParametersAreRejectedByName) {
  CouplingParams params;
  params.max_iterations = 0;
  EXPECT_THROW(make_relaxation(params), InvalidInput);
  params = CouplingParams{};
  params.relative_tolerance = -1.0;
  try {
    make_relaxation(params);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("coupling.relative_tolerance = -1"), std::string::npos) << e.what();
  }
  params = CouplingParams{};
  params.acceleration = CouplingParams::Acceleration::constant;
  params.constant_relaxation = 0.0;
  EXPECT_THROW(make_relaxation(params), InvalidInput);
}

// A rigid leaflet (J) in a model fluid that only adds inertia I_a = 3 J: M(ω_k) = M_ext −
// I_a (ω_k − ω^n)/δt, so ω̃ = a ω_k + ... with a = −3. The coupled answer is the monolithic leaflet
// of inertia J + I_a: trajectories agree to 1e-9 (coupling tolerance 1e-11 over 100 steps) until
// the stop. Step 1 starts on the 90° stop: its second iterate meets a closing added-mass reaction,
// stays clamped (a contact change, so a reset) and μ is not learned; step 2 learns the exact
// μ = 1/4 in 3 evaluations, later steps reuse it and need 2. The coupled leaflet then reaches and
// keeps the block stop with every step converged.
TEST(FixedPointCoupling, RigidLeafletWithAddedMassMatchesTheMonolithicLeaflet) {
  RigidLeafletParams params;
  params.block_deg = 45.0;
  const double added_inertia = 3.0 * params.inertia;
  const double external_moment = 2.0;
  const double dt = 1e-2;
  RigidLeaflet coupled(params);
  RigidLeafletParams monolithic_params = params;
  monolithic_params.inertia += added_inertia;
  RigidLeaflet monolithic(monolithic_params);

  CouplingParams coupling;
  coupling.relative_tolerance = 1e-11;
  coupling.absolute_tolerance = 1e-13;
  const std::unique_ptr<Relaxation> aitken = make_relaxation(coupling);

  bool reached_stop = false;
  for (int n = 1; n <= 200; ++n) {
    const double t_new = n * dt;
    const double omega_n = RigidLeaflet::omega(coupled.state());
    StructureState trial = coupled.state();
    std::vector<Contact> previous_contacts = coupled.state().contacts;
    const FluidResponse response = [&](const Eigen::VectorXd& omega) {
      const StructureState seen = coupled.kinematic_state(omega, t_new, dt);
      const double moment = external_moment - added_inertia * (RigidLeaflet::omega(seen) - omega_n) / dt;
      trial = coupled.trial(StructureLoad{moment}, t_new, dt);
      return trial.velocities;
    };
    const ContactChanged contact_changed = [&] {
      const bool changed = trial.contacts != previous_contacts;
      previous_contacts = trial.contacts;
      return changed;
    };
    const CouplingResult result =
        solve_fixed_point(t_new, coupled.state().velocities, response, *aitken, coupling, contact_changed);
    coupled.commit(trial);
    monolithic.commit(monolithic.trial(StructureLoad{external_moment}, t_new, dt));

    if (RigidLeaflet::contact(monolithic.state()) == Contact::none) {
      EXPECT_EQ(result.iterations, n <= 2 ? 3 : 2) << "step " << n;
      EXPECT_NEAR(RigidLeaflet::theta(coupled.state()), RigidLeaflet::theta(monolithic.state()), 1e-9) << "step " << n;
      EXPECT_NEAR(RigidLeaflet::omega(coupled.state()), RigidLeaflet::omega(monolithic.state()), 1e-9) << "step " << n;
    }
    if (RigidLeaflet::contact(coupled.state()) == Contact::block_stop) reached_stop = true;
    if (reached_stop) {
      EXPECT_EQ(RigidLeaflet::contact(coupled.state()), Contact::block_stop) << "step " << n;
      EXPECT_DOUBLE_EQ(RigidLeaflet::theta_deg(coupled.state()), 45.0);
    }
  }
  EXPECT_TRUE(reached_stop);
  EXPECT_EQ(RigidLeaflet::contact(monolithic.state()), Contact::block_stop);
}
