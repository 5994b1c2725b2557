// SPEC §1: the symmetric viscous form under pure pressure tractions is NOT plane Poiseuille
// (925.9); on [0, 6] x [0, 1], p_in = 500, steady Stokes, the flow rate converges to about 958.3.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/channel_stokes.hpp"

TEST(ChannelFlowRate, SymmetricFormUnderPressureTractionApproaches958) {
  // Convergence table (docs/validation.md, test_channel_flow_rate_long): Q = 951.03, 955.53,
  // 957.24, 957.93, 958.22 at h = 1/8 .. 1/128, order ~1.3 (the inlet/wall corner), extrapolated
  // 958.4. At h = 1/32 the error against 958.3 is -0.11 %: a 0.2 % band holds it with margin and
  // still excludes the gradient-form value 925.9 (-3.4 %) by a factor of 17.
  std::vector<double> rates;
  for (double h : {1.0 / 8, 1.0 / 16, 1.0 / 32}) {
    const auto r = test_support::channel_stokes_flow_rate(h);
    std::printf("h = 1/%g: Q = %.6f, Q_out = %.6f, S(p,p)/(p_in Q) = %.3e\n", 1 / h, r.flow_rate, r.outlet_rate, r.leakage);
    EXPECT_NEAR(r.outlet_rate, r.flow_rate, 1e-9 * r.flow_rate) << "mass conservation";
    rates.push_back(r.flow_rate);
  }
  EXPECT_LT(rates[0], rates[1]);
  EXPECT_LT(rates[1], rates[2]);
  EXPECT_NEAR(rates.back(), 958.3, 0.002 * 958.3);
}
