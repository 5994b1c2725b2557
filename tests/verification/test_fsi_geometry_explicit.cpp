// The geometry-explicit coupling (surface placed once per step at the extrapolated position,
// exact scalar solve in ω) against the paper's fully implicit scheme on the opening phase of
// Test 1 (h = 1/16, dt = 1e-3, θ_block = 45°, t in [0, 0.3]).
#include <gtest/gtest.h>

#include <cstdio>

#include "support/paper_fsi.hpp"

TEST(FsiGeometryExplicit, FollowsTheImplicitSchemeClosely) {
  test_support::PaperFsiOptions o;
  o.t_end = 0.3;
  const auto implicit = test_support::run_paper_fsi(o);
  o.scheme = engine::CouplingScheme::geometry_explicit;
  const auto explicit_ = test_support::run_paper_fsi(o);
  double worst = 0, worst_t = 0, worst_residual = 0;
  for (std::size_t i = 0; i < implicit.size(); ++i) {
    const double d = std::abs(implicit[i].theta_deg - explicit_[i].theta_deg);
    if (d > worst) {
      worst = d;
      worst_t = implicit[i].t;
    }
    worst_residual = std::max(worst_residual, explicit_[i].residual_ratio);
  }
  std::printf("max |θ_explicit - θ_implicit| = %.4f deg at t = %.3f; worst |P_num|/P_visc %.2e\n", worst, worst_t,
              worst_residual);
  // The extrapolated position errs by O(dt^2 θ''): measured 2e-4 degree at most over the opening
  // (θ falls 45° in 0.2 s). 0.01 degree leaves a factor 50 while catching a wrong affine split
  // (which shows as a different opening time: degrees).
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(explicit_.back().theta_deg, 45.0, 1e-9);  // reaches the same stop
  EXPECT_LT(worst_residual, 1e-8);
}

// A moving step solves once: fluid and ω together (FsiParams::joint_velocity_solve). The step that
// reaches the stop solves twice: the joint solve's ω is clamped to 0, and the unit motion's solve
// splits the clamped step off it. A step at rest on a stop, with the moment still holding the
// leaflet there, solves once: ω = 0 whatever the unit motion's moment.
TEST(FsiGeometryExplicit, AMovingStepAndARestingStepSolveOnce) {
  test_support::PaperFsiOptions o;
  o.t_end = 0.3;
  o.scheme = engine::CouplingScheme::geometry_explicit;
  const auto s = test_support::run_paper_fsi(o);
  int resting = 0, moving = 0, arriving = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const long solves = s[i].augmented_solves - s[i - 1].augmented_solves;
    const bool on_stop = s[i - 1].theta_deg == 45.0 && s[i].theta_deg == 45.0;
    const bool in_flight = s[i - 1].theta_deg < 90.0 && s[i].theta_deg > 45.0;
    const bool arrives = s[i - 1].theta_deg > 45.0 && s[i].theta_deg == 45.0;
    if (on_stop) {
      ++resting;
      EXPECT_EQ(solves, 1) << "t = " << s[i].t;
    } else if (in_flight) {
      ++moving;
      EXPECT_EQ(solves, 1) << "t = " << s[i].t;
    } else if (arrives) {
      ++arriving;
      EXPECT_EQ(solves, 2) << "t = " << s[i].t;
    }
  }
  std::printf("%d resting steps, %d moving steps, %d arriving\n", resting, moving, arriving);
  // The opening takes about 0.2 s of the 0.3 (FollowsTheImplicitSchemeClosely): all kinds occur.
  EXPECT_GT(resting, 20);
  EXPECT_GT(moving, 100);
  EXPECT_EQ(arriving, 1);
}

// The joint solve is the affine split's step to the GMRES tolerance, with either augmented solve:
// the same motion, the same loads, and the energy identity as closed.
TEST(FsiGeometryExplicit, JointVelocitySolveIsTheAffineSplitsStep) {
  for (const auto solve : {engine::AugmentedSolve::monolithic, engine::AugmentedSolve::bordered}) {
    test_support::PaperFsiOptions o;
    o.t_end = 0.3;
    o.scheme = engine::CouplingScheme::geometry_explicit;
    o.augmented_solve = solve;
    const auto joint = test_support::run_paper_fsi(o);
    o.joint_velocity_solve = false;
    const auto split = test_support::run_paper_fsi(o);
    ASSERT_EQ(joint.size(), split.size());
    double worst_theta = 0, worst_moment = 0, worst_residual = 0, moment_scale = 0;
    for (std::size_t i = 0; i < joint.size(); ++i) {
      worst_theta = std::max(worst_theta, std::abs(joint[i].theta_deg - split[i].theta_deg));
      worst_moment = std::max(worst_moment, std::abs(joint[i].moment - split[i].moment));
      moment_scale = std::max(moment_scale, std::abs(split[i].moment));
      worst_residual = std::max(worst_residual, joint[i].residual_ratio);
    }
    std::printf("%s: max |θ_joint - θ_split| = %.3e deg, max |ΔM| / max |M| = %.3e, worst |P_num|/P_visc %.2e, "
                "solves %ld against %ld\n",
                solve == engine::AugmentedSolve::bordered ? "bordered" : "monolithic", worst_theta,
                worst_moment / moment_scale, worst_residual, joint.back().augmented_solves,
                split.back().augmented_solves);
    // Both solve to GMRES's relative 1e-12: measured 2.8e-14 degree and 1.6e-14 of the moment
    // (monolithic, whose fresh LU makes both exact), 2.7e-12 degree and 9.5e-13 (bordered, on a
    // stale LU). 1e-9 leaves a factor 300 while a wrong row (a sign, a missing ω term) moves the
    // opening by degrees.
    EXPECT_LT(worst_theta, 1e-9);
    EXPECT_LT(worst_moment / moment_scale, 1e-9);
    EXPECT_LT(worst_residual, 1e-8);
    EXPECT_LT(joint.back().augmented_solves, split.back().augmented_solves * 3 / 4);
  }
}

// Where the leaflet leaves its stop (ω^n tiny, ω^{n+1} set by a large moment) the joint solve's ω
// row must not be weighed by |ω^n| alone: weighed so, its rounding broke the GMRES tolerance in
// the default study's 10° case as the closing pressure released the leaflet (t = 1.198 s). Over
// the first cycle and the release of the second, with a protocol's time scheme and the bordered
// solve, every step in flight solves once, every arrival on a stop twice, and no step more.
TEST(FsiGeometryExplicit, JointSolveHoldsWhereTheLeafletLeavesItsStop) {
  test_support::PaperFsiOptions o = test_support::with_protocol_time_defaults({});
  o.block_deg = 10.0;
  o.t_end = 1.3;
  o.scheme = engine::CouplingScheme::geometry_explicit;
  o.augmented_solve = engine::AugmentedSolve::bordered;
  const auto s = test_support::run_paper_fsi(o);
  int releases = 0, in_flight = 0;
  for (std::size_t i = 2; i < s.size(); ++i) {
    const long solves = s[i].augmented_solves - s[i - 1].augmented_solves;
    const bool on_stop = [](double theta) { return theta == 10.0 || theta == 90.0; }(s[i].theta_deg);
    const bool was_on_stop = s[i - 1].theta_deg == 10.0 || s[i - 1].theta_deg == 90.0;
    EXPECT_LE(solves, 2) << "t = " << s[i].t;
    if (!on_stop && !was_on_stop && s[i - 2].theta_deg != s[i - 1].theta_deg) {
      ++in_flight;
      EXPECT_EQ(solves, 1) << "t = " << s[i].t;
    }
    releases += was_on_stop && !on_stop && s[i - 1].t > 0.85;
  }
  std::printf("%d steps in flight, %d release(s) in the second cycle\n", in_flight, releases);
  EXPECT_GE(releases, 1);  // the closing release of the second cycle (about t = 1.2 s)
  EXPECT_GT(in_flight, 200);
}
