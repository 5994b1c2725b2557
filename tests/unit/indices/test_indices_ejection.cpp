// Ejection detection, cycle selection and the trapezoid statistics over ejection (SPEC §4).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "indices/ejection.hpp"
#include "profiles.hpp"

namespace indices {
namespace {

using testing::sampled_waveform;
constexpr double pi = std::numbers::pi;
// Rounding on a few thousand O(1) operations.
constexpr double rounding = 1e-12;

TEST(Ejection, SineFlowRateEjectsDuringTheFirstHalfOfEachCycle) {
  // Q = sin(2 pi t / T) over two cycles: Q > 0 on (0, T/2) and (T, 3T/2). The samples at t = k T/2
  // hold sin(k pi) ~ 1e-16 instead of 0, which moves an interpolated end by ~1e-16 dt: rounding.
  const double period = 0.8;
  const Waveform flow = sampled_waveform(0.0, 2.0 * period, 2000, [&](double t) { return std::sin(2 * pi * t / period); });
  const Ejection ejection = find_ejection(flow);
  ASSERT_EQ(ejection.intervals.size(), 2u);
  EXPECT_NEAR(ejection.intervals[0].start, 0.0, rounding);
  EXPECT_NEAR(ejection.intervals[0].end, 0.5 * period, rounding);
  EXPECT_NEAR(ejection.intervals[1].start, period, rounding);
  EXPECT_NEAR(ejection.intervals[1].end, 1.5 * period, rounding);
  EXPECT_NEAR(ejection.duration(), period, rounding);
}

TEST(Ejection, LastCycleSelection) {
  const double period = 0.8;
  const Waveform flow = sampled_waveform(0.0, 3.0 * period, 3000, [&](double t) { return std::sin(2 * pi * t / period); });
  const TimeInterval cycle = last_cycle(flow, period);
  EXPECT_NEAR(cycle.start, 2.0 * period, rounding);
  EXPECT_NEAR(cycle.end, 3.0 * period, rounding);
  const Ejection ejection = find_ejection(restrict_to(flow, cycle));
  ASSERT_EQ(ejection.intervals.size(), 1u);
  EXPECT_NEAR(ejection.intervals[0].start, 2.0 * period, rounding);
  EXPECT_NEAR(ejection.intervals[0].end, 2.5 * period, rounding);
  // An incomplete trailing cycle is ignored: the last complete one ends at 2T.
  const Waveform longer = sampled_waveform(0.0, 2.5 * period, 2500, [&](double t) { return std::sin(2 * pi * t / period); });
  EXPECT_NEAR(last_cycle(longer, period).end, 2.0 * period, rounding);
  EXPECT_THROW(last_cycle(flow, 4.0 * period), std::invalid_argument);
}

TEST(Ejection, MeansAndPeaksOfSineWaveforms) {
  // Over ejection (0, T/2) of Q = sin(w t): mean sin = 2/pi, mean sin^2 = 1/2 (not (2/pi)^2), peak 1
  // (t = T/4 is a sample). Trapezoid with 1000 steps per half cycle: error O(dt^2) ~ 1e-6; tolerance 1e-5.
  const double period = 1.0;
  const auto q = [&](double t) { return std::sin(2 * pi * t / period); };
  const Waveform flow = sampled_waveform(0.0, period, 2000, q);
  const Waveform square = sampled_waveform(0.0, period, 2000, [&](double t) { return q(t) * q(t); });
  const Ejection ejection = find_ejection(flow);
  EXPECT_NEAR(ejection_mean(flow, ejection), 2.0 / pi, 1e-5);
  EXPECT_NEAR(ejection_mean(square, ejection), 0.5, 1e-5);
  EXPECT_NEAR(ejection_peak(flow, ejection), 1.0, rounding);
  const MeanAndPeak both = ejection_mean_and_peak(square, ejection);
  EXPECT_NEAR(both.peak, 1.0, rounding);
  EXPECT_NEAR(both.mean, ejection_mean(square, ejection), rounding);
  // Flow-weighted mean of Q itself: int sin^2 / int sin = (T/4) / (T/pi) = pi/4.
  EXPECT_NEAR(flow_weighted_mean(flow, flow, ejection), pi / 4.0, 1e-5);
}

TEST(Ejection, ZeroCrossingBetweenSamplesIsInterpolated) {
  // Q = t - 0.35 sampled every 0.1 on [0, 1]: ejection (0.35, 1]. The integrands are linear, so the
  // trapezoid with the interpolated end is exact: int_ej 1 dt = 0.65, int_ej Q dt = 0.65^2 / 2.
  const Waveform flow = sampled_waveform(0.0, 1.0, 10, [](double t) { return t - 0.35; });
  const Waveform one = sampled_waveform(0.0, 1.0, 10, [](double) { return 1.0; });
  const Ejection ejection = find_ejection(flow);
  ASSERT_EQ(ejection.intervals.size(), 1u);
  EXPECT_NEAR(ejection.intervals[0].start, 0.35, rounding);
  EXPECT_NEAR(ejection.intervals[0].end, 1.0, rounding);
  EXPECT_NEAR(ejection_integral(one, ejection), 0.65, rounding);
  EXPECT_NEAR(ejection_integral(flow, ejection), 0.5 * 0.65 * 0.65, rounding);
  EXPECT_NEAR(ejection_peak(flow, ejection), 0.65, rounding);
  EXPECT_NEAR(value_at(flow, 0.35), 0.0, rounding);
}

TEST(Ejection, NoForwardFlowGivesAnEmptyEjection) {
  const Waveform flow = sampled_waveform(0.0, 1.0, 10, [](double) { return -1.0; });
  const Ejection ejection = find_ejection(flow);
  EXPECT_TRUE(ejection.empty());
  EXPECT_THROW(ejection_mean(flow, ejection), std::invalid_argument);
  EXPECT_THROW(ejection_peak(flow, ejection), std::invalid_argument);
}

}  // namespace
}  // namespace indices
