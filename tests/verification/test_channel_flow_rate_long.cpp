// Long: the convergence table of the SPEC §1 flow rate (symmetric form, pure pressure
// tractions, steady Stokes) down to h = 1/128, with Richardson extrapolation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/channel_stokes.hpp"

TEST(ChannelFlowRateLong, ConvergenceTableExtrapolatesTo958) {
  std::vector<double> rates;
  for (int n : {8, 16, 32, 64, 128}) {
    rates.push_back(test_support::channel_stokes_flow_rate(1.0 / n).flow_rate);
    std::printf("h = 1/%d: Q = %.6f\n", n, rates.back());
  }
  const std::size_t k = rates.size() - 1;
  const double ratio = (rates[k - 1] - rates[k - 2]) / (rates[k] - rates[k - 1]);
  const double order = std::log2(ratio);
  const double extrapolated = rates[k] + (rates[k] - rates[k - 1]) / (ratio - 1.0);
  std::printf("observed order %.3f, extrapolated Q = %.4f\n", order, extrapolated);
  // The last three levels must agree on an order (monotone, ratio > 1) before extrapolating.
  ASSERT_GT(ratio, 1.5);
  // SPEC's 958.3 is quoted to 4 digits from a body-fitted P2/P1 run: 0.05 % covers that rounding.
  EXPECT_NEAR(extrapolated, 958.3, 0.0005 * 958.3);
}
