// The paper's Test 2 geometry (SPEC §5): the aortic sinus, a bulge of the wall just downstream
// of the hinge (y_wall = 1 + 0.35 sin^2(pi (x - 2)/1.6) on [2, 3.6]); the same valve (θ_block =
// 45°) opens to its stop under the positive pressure phase, and the budget closes.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/paper_fsi.hpp"

TEST(FsiSinus, ValveOpensInTheSinusGeometry) {
  test_support::PaperFsiOptions o;  // h = 1/16, dt = 1e-3
  o.sinus = true;
  o.t_end = 0.3;
  const auto s = test_support::run_paper_fsi(o);
  double worst = 0;
  for (const auto& x : s) worst = std::max(worst, x.residual_ratio);
  std::printf("sinus: θ(0.3) = %.3f deg, worst |P_num|/P_visc %.2e\n", s.back().theta_deg, worst);
  EXPECT_NEAR(s.back().theta_deg, 45.0, 1e-9);
  EXPECT_LT(worst, 1e-8);
}
