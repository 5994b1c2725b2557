// The rigid leaflet's BDF2 scheme (RigidLeafletParams::time_scheme = bdf2): second order against
// an exact solution where the mid-point scheme is first order, its energy identity with the
// history term, the Euler (mid-point) steps where the history is missing or not smooth, and the
// checkpoint of the second time level; the affine answer to the moment off the stops.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "engine/common/errors.hpp"
#include "engine/structure/rigid_leaflet.hpp"
#include "unit/structure/leaflet_test_util.hpp"

using namespace engine;
using leaflet_test::bits;
using leaflet_test::step;

namespace {

constexpr double pi = std::numbers::pi;

// J ω̇ = M0 cos(2πt/T), θ̇ = −ω from θ0, ω0: ω = ω0 + a sin(2πt/T), a = M0 T/(2πJ);
// θ = θ0 − ω0 t + a T/(2π) (cos(2πt/T) − 1). The errors in (θ, ω) at t = T/2, max of the two.
struct OscillatorError {
  double theta = 0.0, omega = 0.0;
};

OscillatorError oscillator_error(TimeScheme scheme, int steps) {
  const double period = 0.8, moment0 = 0.4, omega0 = 0.1, theta0_deg = 55.0;
  const double end = 0.5 * period, dt = end / steps;
  RigidLeaflet leaflet(leaflet_test::free_params(10.0, theta0_deg, omega0, scheme));
  const double a = moment0 * period / (2.0 * pi * leaflet.params().inertia);
  for (int n = 1; n <= steps; ++n) step(leaflet, moment0 * std::cos(2.0 * pi * n * dt / period), dt);
  const StructureState& s = leaflet.state();
  EXPECT_EQ(RigidLeaflet::contact(s), Contact::none);  // the motion stays within the stops
  const double w = 2.0 * pi * end / period;
  const double theta_exact = theta0_deg * pi / 180.0 - omega0 * end + a * period / (2.0 * pi) * (std::cos(w) - 1.0);
  const double omega_exact = omega0 + a * std::sin(w);
  return {std::abs(RigidLeaflet::theta(s) - theta_exact), std::abs(RigidLeaflet::omega(s) - omega_exact)};
}

}  // namespace

// Observed orders over 50, 100, 200, 400 steps (printed; measured 2.01 in θ and 3.0 in ω at this
// end time, where sin vanishes): BDF2 ≥ 1.9 in θ and ω in the last halving (its
// one Euler start step adds O(δt²) once); the mid-point scheme's ω is first order (0.9–1.1).
TEST(RigidLeafletBdf2, SecondOrderInThetaAndOmegaWhereTheMidPointSchemeIsFirstOrderInOmega) {
  std::vector<OscillatorError> bdf2, euler;
  for (const int steps : {50, 100, 200, 400}) {
    bdf2.push_back(oscillator_error(TimeScheme::bdf2, steps));
    euler.push_back(oscillator_error(TimeScheme::euler, steps));
  }
  const auto order = [](double coarse, double fine) { return std::log2(coarse / fine); };
  for (std::size_t k = 1; k < bdf2.size(); ++k) {
    SCOPED_TRACE("halving " + std::to_string(k));
    std::printf("halving %zu: BDF2 orders theta %.3f omega %.3f; mid-point orders theta %.3f omega %.3f\n", k,
                order(bdf2[k - 1].theta, bdf2[k].theta), order(bdf2[k - 1].omega, bdf2[k].omega),
                order(euler[k - 1].theta, euler[k].theta), order(euler[k - 1].omega, euler[k].omega));
    EXPECT_GT(order(bdf2[k - 1].theta, bdf2[k].theta), 1.8);
    EXPECT_GT(order(bdf2[k - 1].omega, bdf2[k].omega), 1.8);
    EXPECT_NEAR(order(euler[k - 1].omega, euler[k].omega), 1.0, 0.1);
  }
  EXPECT_GT(order(bdf2[2].theta, bdf2[3].theta), 1.9);
  EXPECT_GT(order(bdf2[2].omega, bdf2[3].omega), 1.9);
  EXPECT_LT(bdf2.back().omega, 0.01 * euler.back().omega);  // and far smaller at the finest step
}

// ω^{n+1} M = (E_s^{n+1} − E_s^n)/δt + history_power + D_struct, each term by its formula, to
// round-off (1e-12 of the largest term) under a moment of either sign; the first step is a
// mid-point step (no history, the mid-point D_struct).
TEST(RigidLeafletBdf2, EnergyIdentityWithTheHistoryTermHoldsToRoundOff) {
  const double dt = 2e-3;
  RigidLeaflet leaflet(leaflet_test::free_params(10.0, 50.0, -0.4, TimeScheme::bdf2));
  const double inertia = leaflet.params().inertia;
  double omega_old = 0.0;  // ω^{n−1}
  for (int n = 1; n <= 100; ++n) {
    const double moment = 0.5 * std::sin(0.3 * n) + 0.1;
    const double energy_before = leaflet.kinetic_energy(leaflet.state());
    const double omega_n = RigidLeaflet::omega(leaflet.state());
    const StructureState& state = step(leaflet, moment, dt);
    ASSERT_EQ(RigidLeaflet::contact(state), Contact::none);
    const double omega = RigidLeaflet::omega(state);
    if (n == 1) {
      EXPECT_DOUBLE_EQ(omega, omega_n + dt * moment / inertia);
      EXPECT_EQ(state.history_power, 0.0);
      EXPECT_DOUBLE_EQ(state.dissipation, inertia * (omega - omega_n) * (omega - omega_n) / (2 * dt));
    } else {
      EXPECT_NEAR(inertia * (3 * omega - 4 * omega_n + omega_old) / (2 * dt), moment, 1e-11);
      const double d2 = omega - 2 * omega_n + omega_old;
      EXPECT_NEAR(state.dissipation, inertia * d2 * d2 / (4 * dt), 1e-12);
      const double history = ((2 * omega - omega_n) * (2 * omega - omega_n) - omega * omega) -
                             ((2 * omega_n - omega_old) * (2 * omega_n - omega_old) - omega_n * omega_n);
      EXPECT_NEAR(state.history_power, inertia * history / (4 * dt), 1e-10);
    }
    const double energy_rate = (leaflet.kinetic_energy(state) - energy_before) / dt;
    const double scale = std::abs(energy_rate) + std::abs(state.history_power) + state.dissipation + std::abs(omega * moment);
    EXPECT_NEAR(state.load_power, energy_rate + state.history_power + state.dissipation, 1e-12 * scale) << "step " << n;
    omega_old = omega_n;
  }
}

// Where the history is missing or not smooth the step is the mid-point scheme's: after a change
// of δt, and on the release from a stop (the clamp set ω to 0). The step after the release is BDF2
// again (its history, the stop and the release, is a real solution).
TEST(RigidLeafletBdf2, MidPointStepsAfterAChangeOfStepAndOffAStop) {
  RigidLeaflet bdf2(leaflet_test::free_params(45.0, 60.0, 0.0, TimeScheme::bdf2));
  for (int n = 0; n < 3; ++n) step(bdf2, 0.05, 1e-3);
  EXPECT_NE(bdf2.state().history_power, 0.0);  // steps 2 and 3 were BDF2 steps
  const double omega_n = RigidLeaflet::omega(bdf2.state());
  // A step of another δt: (θ, ω) advanced from the committed state by the mid-point scheme.
  const StructureState& changed = step(bdf2, 0.05, 2e-3);
  EXPECT_EQ(changed.history_power, 0.0);
  EXPECT_EQ(changed.time_step, 2e-3);
  EXPECT_DOUBLE_EQ(RigidLeaflet::omega(changed), omega_n + 2e-3 * 0.05 / bdf2.params().inertia);

  // Onto the block stop and off it.
  int guard = 0;
  while (RigidLeaflet::contact(step(bdf2, 2000.0, 1e-3)) == Contact::none && ++guard < 1000) {}
  ASSERT_EQ(RigidLeaflet::contact(bdf2.state()), Contact::block_stop);
  const StructureState released = step(bdf2, -2000.0, 1e-3);
  EXPECT_EQ(RigidLeaflet::contact(released), Contact::none);
  EXPECT_EQ(released.history_power, 0.0);
  EXPECT_DOUBLE_EQ(RigidLeaflet::omega(released), -1e-3 * 2000.0 / bdf2.params().inertia);
  EXPECT_DOUBLE_EQ(RigidLeaflet::theta(released), 45.0 * pi / 180.0 + 0.5 * 1e-6 * 2000.0 / bdf2.params().inertia);
  const StructureState after = step(bdf2, -2000.0, 1e-3);
  EXPECT_DOUBLE_EQ(RigidLeaflet::omega(after),
                   (4.0 * RigidLeaflet::omega(released) - 0.0 - 2e-3 * 2000.0 / bdf2.params().inertia) / 3.0);
  EXPECT_NE(after.history_power, 0.0);
}

// The checkpoint carries the state before the committed one: a restored BDF2 leaflet goes on bit
// for bit; an Euler leaflet refuses it, naming valve.time_scheme.
TEST(RigidLeafletBdf2, CheckpointCarriesTheSecondTimeLevel) {
  RigidLeaflet original(leaflet_test::free_params(20.0, 60.0, 0.2, TimeScheme::bdf2));
  for (int n = 0; n < 30; ++n) step(original, 0.3 * std::sin(0.2 * n), 1e-3);
  const std::vector<double> data = original.checkpoint_data();
  RigidLeaflet restored(leaflet_test::free_params(20.0, 60.0, 0.2, TimeScheme::bdf2));
  restored.restore_checkpoint_data(data);
  EXPECT_EQ(bits(restored.checkpoint_data()), bits(data));
  for (int n = 30; n < 60; ++n) {
    step(original, 0.3 * std::sin(0.2 * n), 1e-3);
    step(restored, 0.3 * std::sin(0.2 * n), 1e-3);
  }
  EXPECT_EQ(bits(restored.checkpoint_data()), bits(original.checkpoint_data()));
  EXPECT_NE(original.state().history_power, 0.0);  // the steps were BDF2 steps

  RigidLeaflet euler(leaflet_test::free_params(20.0, 60.0, 0.2, TimeScheme::euler));
  try {
    euler.restore_checkpoint_data(data);
    FAIL() << "an Euler leaflet took a BDF2 checkpoint";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("valve.time_scheme"), std::string::npos) << e.what();
  }
}

// Structure::affine_answer, which the geometry-explicit step's joint solve for ω relies on: off the
// stops the trial's ω is offset + per_moment M for any moment, under either scheme (exactly: the
// trial computes it so); on a stop, and for a fixed leaflet, there is none (a release rule and no
// answer to the load).
TEST(RigidLeafletBdf2, AffineAnswerIsTheTrialsVelocityOffTheStops) {
  for (const TimeScheme scheme : {TimeScheme::euler, TimeScheme::bdf2}) {
    RigidLeaflet leaflet(leaflet_test::free_params(45.0, 60.0, 0.3, scheme));
    for (int n = 0; n < 3; ++n) step(leaflet, 0.05, 1e-3);
    const double t_new = leaflet.state().time + 1e-3;
    const auto answer = leaflet.affine_answer(t_new, 1e-3);
    ASSERT_TRUE(answer.has_value());
    const double inertia = leaflet.params().inertia;
    EXPECT_DOUBLE_EQ(answer->per_moment, scheme == TimeScheme::bdf2 ? 2e-3 / (3.0 * inertia) : 1e-3 / inertia);
    for (const double moment : {-40.0, 0.0, 0.7, 25.0})
      EXPECT_EQ(RigidLeaflet::omega(leaflet.trial(StructureLoad{moment}, t_new, 1e-3)),
                answer->offset + answer->per_moment * moment)
          << "moment " << moment;
    int guard = 0;
    while (RigidLeaflet::contact(step(leaflet, 2000.0, 1e-3)) == Contact::none && ++guard < 1000) {}
    ASSERT_EQ(RigidLeaflet::contact(leaflet.state()), Contact::block_stop);
    EXPECT_FALSE(leaflet.affine_answer(leaflet.state().time + 1e-3, 1e-3).has_value());
  }
  RigidLeafletParams fixed = leaflet_test::free_params(45.0, 60.0);
  fixed.mode = MotionMode::fixed;
  fixed.fixed_theta_deg = 60.0;
  EXPECT_FALSE(RigidLeaflet(fixed).affine_answer(1e-3, 1e-3).has_value());
}
