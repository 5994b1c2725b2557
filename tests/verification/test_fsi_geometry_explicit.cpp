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
