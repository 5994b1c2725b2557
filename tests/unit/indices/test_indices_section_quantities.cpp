// Section quantities on analytic profiles (SPEC §4 table): flat, parabolic, top-hat jet, and the
// half/full-channel factor 2.
#include <gtest/gtest.h>

#include <cmath>

#include "indices/section_quantities.hpp"
#include "profiles.hpp"

namespace indices {
namespace {

using testing::sampled_profile;

// Rounding on sums of a few thousand O(1) terms.
constexpr double rounding = 1e-12;

TEST(SectionQuantities, FlatProfileJetAreaIsTheWidth) {
  // u = U on [-1, 1]: the trapezoid rule is exact for a constant, so every value is exact to rounding.
  const double velocity = 25.0;
  const SectionProfile profile =
      sampled_profile(-1.0, 1.0, 17, [&](double) { return velocity; }, ChannelExtent::full, [](double y) { return 100.0 + 3.0 * y; });
  const SectionQuantities q = section_quantities(profile);
  EXPECT_NEAR(q.width, 2.0, rounding);
  EXPECT_NEAR(q.flow_rate, 2.0 * velocity, 1e-10);
  EXPECT_NEAR(q.jet_area, 2.0, rounding);
  EXPECT_NEAR(q.peak_velocity, q.mean_velocity, 1e-10);
  EXPECT_NEAR(q.mean_pressure, 100.0, 1e-10);  // linear p: trapezoid exact, mean = value at the centre
  EXPECT_NEAR(flow_rate(profile), q.flow_rate, rounding);
  EXPECT_NEAR(jet_area(profile), q.jet_area, rounding);
  EXPECT_NEAR(mean_pressure(profile), q.mean_pressure, rounding);
  EXPECT_NEAR(peak_velocity(profile), velocity, rounding);
}

TEST(SectionQuantities, ParabolicProfileJetAreaIsFiveThirdsOfTheHalfWidth) {
  // u = 1 - (y/h)^2 on [-h, h]: int u = 4h/3, int u^2 = 16h/15, A_jet = (4h/3)^2 / (16h/15) = 5h/3.
  // The trapezoid rule is second order: with 2001 samples (dy = 1e-3 h) the relative error is
  // O(dy^2) ~ 1e-6; tolerance 1e-5 h. The order itself is checked by halving dy (ratio 4 within 2 %).
  const double h = 1.0;
  const auto parabola = [h](double y) { return 1.0 - (y / h) * (y / h); };
  const SectionProfile fine = sampled_profile(-h, h, 2001, parabola);
  EXPECT_NEAR(jet_area(fine), 5.0 * h / 3.0, 1e-5 * h);
  EXPECT_NEAR(flow_rate(fine), 4.0 * h / 3.0, 1e-5 * h);
  EXPECT_NEAR(peak_velocity(fine), 1.0, rounding);  // the axis is a sample
  const double error_coarse = std::abs(jet_area(sampled_profile(-h, h, 41, parabola)) - 5.0 * h / 3.0);
  const double error_fine = std::abs(jet_area(sampled_profile(-h, h, 81, parabola)) - 5.0 * h / 3.0);
  EXPECT_NEAR(error_coarse / error_fine, 4.0, 0.08);
}

TEST(SectionQuantities, TopHatJetAreaIsTheJetWidthDespiteBackflow) {
  // u = U on |y| < b/2, -beta U elsewhere in a section of width W = 2. Only the forward part counts:
  // A_jet = (U b)^2 / (U^2 b) = b. The jump is a ramp of width eps = 1e-9 between samples; its
  // positive triangle adds at most U eps to int u, so the tolerance is 10 eps (relative to b = 0.6).
  const double b = 0.6, eps = 1e-9, velocity = 40.0, beta = 0.2;
  SectionProfile profile;
  for (double y : {-1.0, -0.5 * b - eps, -0.5 * b, 0.0, 0.5 * b, 0.5 * b + eps, 1.0}) {
    profile.y.push_back(y);
    profile.ux.push_back(std::abs(y) <= 0.5 * b ? velocity : -beta * velocity);
    profile.p.push_back(0.0);
  }
  const SectionQuantities q = section_quantities(profile);
  EXPECT_NEAR(q.jet_area, b, 10.0 * eps);
  EXPECT_NEAR(q.forward_flow_rate, velocity * b, 10.0 * eps * velocity);
  EXPECT_NEAR(q.flow_rate, velocity * b - beta * velocity * (2.0 - b), 10.0 * eps * velocity);
  EXPECT_NEAR(q.peak_velocity, velocity, rounding);
}

TEST(SectionQuantities, ZeroCrossingInsideASegmentCountsOnlyThePositiveTriangle) {
  // Two samples u = 2 at y = 0 and u = -2 at y = 1: the interpolant is positive on [0, 1/2]; the
  // trapezoid on {0, 1/2} gives int u = 1/2, int u^2 = 1, A_jet = 1/4 (exact arithmetic).
  const SectionProfile profile{{0.0, 1.0}, {2.0, -2.0}, {0.0, 0.0}, ChannelExtent::full};
  const SectionQuantities q = section_quantities(profile);
  EXPECT_NEAR(q.forward_flow_rate, 0.5, rounding);
  EXPECT_NEAR(q.jet_area, 0.25, rounding);
  EXPECT_NEAR(q.flow_rate, 0.0, rounding);
}

TEST(SectionQuantities, NoForwardFlowGivesZeroJetArea) {
  const SectionProfile profile = sampled_profile(-1.0, 1.0, 5, [](double) { return -3.0; });
  EXPECT_EQ(jet_area(profile), 0.0);
}

TEST(SectionQuantities, HalfToFullChannelDoublesFlowRateAndAreas) {
  // The half profile u = 1 - y^2 on [0, 1] mirrored to [-1, 1]: Q and A_jet double exactly (the
  // mirrored trapezoid sums are the half sums twice, to rounding); V_max and p_mean are unchanged.
  const SectionProfile half = sampled_profile(0.0, 1.0, 33, [](double y) { return 1.0 - y * y; }, ChannelExtent::half,
                                              [](double y) { return 7.0 + y * y; });
  const SectionProfile full = to_full_channel(half);
  ASSERT_EQ(full.y.size(), 2 * half.y.size() - 1);
  EXPECT_EQ(full.extent, ChannelExtent::full);
  EXPECT_EQ(full.y.front(), -1.0);
  EXPECT_EQ(full.ux.front(), half.ux.back());

  // The half-channel sums, as a half-channel user would compute them (same trapezoid, by hand).
  double half_flow = 0.0, half_square = 0.0, half_pressure = 0.0;
  for (std::size_t i = 0; i + 1 < half.y.size(); ++i) {
    const double dy = half.y[i + 1] - half.y[i];
    half_flow += 0.5 * (half.ux[i] + half.ux[i + 1]) * dy;
    half_square += 0.5 * (half.ux[i] * half.ux[i] + half.ux[i + 1] * half.ux[i + 1]) * dy;
    half_pressure += 0.5 * (half.p[i] + half.p[i + 1]) * dy;
  }
  const SectionQuantities q = section_quantities(full);
  EXPECT_NEAR(q.flow_rate, 2.0 * half_flow, rounding);
  EXPECT_NEAR(q.flow_rate, full_channel_flow_rate(half_flow), rounding);
  EXPECT_NEAR(q.jet_area, 2.0 * half_flow * half_flow / half_square, rounding);
  EXPECT_NEAR(q.width, 2.0, rounding);
  EXPECT_NEAR(q.mean_pressure, half_pressure / 1.0, rounding);
  EXPECT_NEAR(q.peak_velocity, 1.0, rounding);
  // Mixing is refused: the half profile itself is not accepted by the section functions.
  EXPECT_THROW(flow_rate(half), std::invalid_argument);
  EXPECT_THROW(to_full_channel(full), std::invalid_argument);
}

}  // namespace
}  // namespace indices
