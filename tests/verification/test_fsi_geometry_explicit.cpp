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

// A moving step solves twice (the step's right-hand side and the unit motion); a step at rest
// on a stop, with the moment still holding the leaflet there, needs only the first: ω = 0
// whatever the unit motion's moment (FsiSolver::step_geometry_explicit).
TEST(FsiGeometryExplicit, ARestingStepSolvesOnce) {
  test_support::PaperFsiOptions o;
  o.t_end = 0.3;
  o.scheme = engine::CouplingScheme::geometry_explicit;
  const auto s = test_support::run_paper_fsi(o);
  int resting = 0, moving = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const long solves = s[i].augmented_solves - s[i - 1].augmented_solves;
    const bool on_stop = s[i - 1].theta_deg == 45.0 && s[i].theta_deg == 45.0;
    const bool in_flight = s[i - 1].theta_deg < 90.0 && s[i].theta_deg > 45.0;
    if (on_stop) {
      ++resting;
      EXPECT_EQ(solves, 1) << "t = " << s[i].t;
    } else if (in_flight) {
      ++moving;
      EXPECT_EQ(solves, 2) << "t = " << s[i].t;
    }
  }
  std::printf("%d resting steps, %d moving steps\n", resting, moving);
  // The opening takes about 0.2 s of the 0.3 (FollowsTheImplicitSchemeClosely): both kinds occur.
  EXPECT_GT(resting, 20);
  EXPECT_GT(moving, 100);
}
