// Transvalvular gradients (SPEC §4, INDICES-REFERENCE A0–A1) on analytic waveforms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "indices/pressure_gradient.hpp"
#include "indices/units.hpp"
#include "profiles.hpp"

namespace indices {
namespace {

using testing::sampled_waveform;
constexpr double pi = std::numbers::pi;

TEST(PressureGradient, SimplifiedFourVSquaredReadsSixPointSevenPercentHighAtUnitDensity) {
  // V_VC = 200 cm/s, V_V = 0, rho = 1: rho/2 V^2 = 20000 dyn/cm^2 = 15.0012 mmHg, 4 V^2 = 16 mmHg.
  // Ratio 4 / 3.7503 = 1.0666 (A0 gives 6.7 %); exact arithmetic, tolerance 1e-4 on the ratio.
  const Waveform zero = sampled_waveform(0.0, 1.0, 4, [](double) { return 0.0; });
  const Waveform jet = sampled_waveform(0.0, 1.0, 4, [](double) { return 200.0; });
  const Waveform physical = to_mmHg(doppler_gradient(1.0, zero, jet));
  const Waveform clinical = simplified_doppler_gradient_mmHg(jet);
  EXPECT_NEAR(physical.values[2], 15.0012, 1e-4);
  EXPECT_NEAR(clinical.values[2], 16.0, 1e-12);
  EXPECT_NEAR(clinical.values[2] / physical.values[2] - 1.0, 0.0666, 1e-4);
}

TEST(PressureGradient, DopplerMeanIsTheMeanOfTheInstantaneousGradient) {
  // V_VC = V0 sin(pi t / T_ej), V_V = a V_VC, Q = sin over one cycle with ejection (0, T/2):
  // mean of rho/2 (V_VC^2 - V_V^2) = rho/2 V0^2 (1 - a^2) / 2, while rho/2 <V>^2 would give the
  // factor (2/pi)^2 = 0.405 instead of 1/2. Trapezoid, 1000 steps per ejection: tolerance 1e-5 relative.
  const double rho = 1.0, v0 = 300.0, a = 0.25, period = 1.0;
  const Waveform flow = sampled_waveform(0.0, period, 2000, [&](double t) { return std::sin(2 * pi * t / period); });
  const Waveform jet = sampled_waveform(0.0, period, 2000, [&](double t) { return v0 * std::max(0.0, std::sin(2 * pi * t / period)); });
  Waveform ventricle = jet;
  for (double& v : ventricle.values) v *= a;
  const Ejection ejection = find_ejection(flow);
  const MeanAndPeak gradient = ejection_mean_and_peak(doppler_gradient(rho, ventricle, jet), ejection);
  const double expected_mean = 0.5 * rho * v0 * v0 * (1.0 - a * a) / 2.0;
  EXPECT_NEAR(gradient.mean / expected_mean, 1.0, 1e-5);
  EXPECT_NEAR(gradient.peak, 0.5 * rho * v0 * v0 * (1.0 - a * a), 1e-9);
}

TEST(PressureGradient, CatheterNetAndTheSummaryAgree) {
  // p_V = 3000 + 1000 sin, p_VC = 1000, p_A = 2000 (dyn/cm^2) over the ejection of Q = sin:
  // TPG_VC = 2000 + 1000 sin, mean = 2000 + 1000 * 2/pi, peak 3000; TPG_net = mean - 1000.
  // Trapezoid error O(dt^2) on the sine part: tolerance 1e-3 dyn/cm^2 (1e-6 mmHg).
  const double period = 1.0;
  const auto s = [&](double t) { return std::sin(2 * pi * t / period); };
  GradientInputs inputs;
  inputs.rho = 1.0;
  inputs.ventricle_pressure = sampled_waveform(0.0, period, 2000, [&](double t) { return 3000.0 + 1000.0 * s(t); });
  inputs.vena_contracta_pressure = sampled_waveform(0.0, period, 2000, [](double) { return 1000.0; });
  inputs.aorta_pressure = sampled_waveform(0.0, period, 2000, [](double) { return 2000.0; });
  inputs.ventricle_peak_velocity = sampled_waveform(0.0, period, 2000, [](double) { return 50.0; });
  inputs.vena_contracta_peak_velocity = sampled_waveform(0.0, period, 2000, [](double) { return 250.0; });
  const Waveform flow = sampled_waveform(0.0, period, 2000, s);
  const Ejection ejection = find_ejection(flow);

  const MeanAndPeak catheter =
      ejection_mean_and_peak(catheter_gradient(inputs.ventricle_pressure, inputs.vena_contracta_pressure), ejection);
  EXPECT_NEAR(catheter.mean, 2000.0 + 2000.0 / pi, 1e-3);
  EXPECT_NEAR(catheter.peak, 3000.0, 1e-9);
  const MeanAndPeak net = ejection_mean_and_peak(net_gradient(inputs.ventricle_pressure, inputs.aorta_pressure), ejection);
  EXPECT_NEAR(catheter.mean - net.mean, 1000.0, 1e-9);

  const PressureGradients all = pressure_gradients(inputs, ejection);
  EXPECT_NEAR(all.tpg_catheter_mmHg.mean, units::to_mmHg(catheter.mean), 1e-12);
  EXPECT_NEAR(all.tpg_net_mmHg.peak, units::to_mmHg(2000.0), 1e-12);
  EXPECT_NEAR(all.tpg_doppler_mmHg.mean, units::to_mmHg(0.5 * (250.0 * 250.0 - 50.0 * 50.0)), 1e-9);
  EXPECT_NEAR(all.tpg_doppler_simplified_mmHg.mean, 4.0 * 2.5 * 2.5, 1e-9);
}

TEST(PressureGradient, MismatchedTimeSamplesAreRefused) {
  const Waveform a = sampled_waveform(0.0, 1.0, 10, [](double) { return 1.0; });
  const Waveform b = sampled_waveform(0.0, 1.1, 10, [](double) { return 1.0; });
  const Waveform c = sampled_waveform(0.0, 1.0, 11, [](double) { return 1.0; });
  EXPECT_THROW(catheter_gradient(a, b), std::invalid_argument);
  EXPECT_THROW(net_gradient(a, c), std::invalid_argument);
  EXPECT_THROW(doppler_gradient(0.0, a, a), std::invalid_argument);
}

}  // namespace
}  // namespace indices
