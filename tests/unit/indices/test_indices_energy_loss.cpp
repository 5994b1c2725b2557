// Energy loss (Garcia 2000), ELCo and pressure recovery (Garcia 2003): INDICES-REFERENCE A3–A4.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "indices/energy_loss.hpp"
#include "indices/units.hpp"
#include "profiles.hpp"

namespace indices {
namespace {

using testing::sampled_waveform;
constexpr double pi = std::numbers::pi;
constexpr double rounding = 1e-12;

TEST(EnergyLoss, WorkedCheckOfIndicesReferenceA4) {
  // rho = 1, V_VC = 400 cm/s, r = 0.2: rho/2 V^2 = 60.01 mmHg, PR = 19.20 mmHg, EL = 38.40 mmHg.
  // The reference quotes 2 decimals: tolerance 0.01 mmHg.
  const double rho = 1.0, velocity = 400.0, r = 0.2;
  EXPECT_NEAR(units::to_mmHg(0.5 * rho * velocity * velocity), 60.01, 0.01);
  EXPECT_NEAR(units::to_mmHg(pressure_recovery_theory(rho, velocity, r)), 19.20, 0.01);
  EXPECT_NEAR(units::to_mmHg(energy_loss(rho, velocity, r)), 38.40, 0.01);
  // Control-volume closure (A3): EL = rho/2 V^2 - PR when V_V = V_A = 0 ... + rho/2 V_A^2 (V_A = r V_VC).
  const double closure = 0.5 * rho * velocity * velocity - pressure_recovery_theory(rho, velocity, r) -
                         0.5 * rho * (r * velocity) * (r * velocity);
  EXPECT_NEAR(energy_loss(rho, velocity, r), closure, 1e-9);
}

TEST(EnergyLoss, ClinicalFormsCarryTheFactorFourAndTenToTheMinusFour) {
  // Clinical EL = 4 V^2 (1 - r)^2 [m/s -> mmHg] = 4 * 16 * 0.64 = 40.96 (4/3.7503 above the CGS
  // 38.40); from flow, Q = 400 mL/s through EOA = 1 cm^2 in A_A = 5 cm^2 is the same V = 4 m/s:
  // 4e-4 (Q/EOA)^2 (1 - r)^2 = 40.96 (without the 1e-4 it would read 409600). Exact arithmetic.
  EXPECT_NEAR(energy_loss_mmHg(4.0, 0.2), 40.96, 1e-12);
  EXPECT_NEAR(energy_loss_from_flow_mmHg(400.0, 1.0, 5.0), 40.96, 1e-12);
  EXPECT_NEAR(pressure_recovery_theory_mmHg(4.0, 0.2), 4.0 * 16.0 * 2.0 * 0.2 * 0.8, 1e-12);
  EXPECT_NEAR(energy_loss_mmHg(4.0, 0.2) / units::to_mmHg(energy_loss(1.0, 400.0, 0.2)),
              units::clinical_bernoulli_factor / units::dynamic_pressure_mmHg(1.0, 1.0), 1e-12);
}

TEST(EnergyLoss, EnergyLossCoefficientIdentity) {
  // EL = rho Q^2 / (2 ELCo^2) with Q = EOA V_VC (A3.3), and ELCo > EOA. Exact algebra: rounding.
  const double rho = 1.06, eoa = 0.8, aortic_area = 3.0, velocity = 350.0;
  const double coefficient = energy_loss_coefficient(eoa, aortic_area);
  EXPECT_NEAR(coefficient, eoa * aortic_area / (aortic_area - eoa), rounding);
  EXPECT_GT(coefficient, eoa);
  const double flow = eoa * velocity;
  EXPECT_NEAR(energy_loss(rho, velocity, orifice_ratio(eoa, aortic_area)) / (rho * flow * flow / (2.0 * coefficient * coefficient)),
              1.0, rounding);
}

TEST(EnergyLoss, FlowWeightedOverEjection) {
  // V_VC = V0 sin(2 pi t), Q = EOA V_VC, fixed r: int EL Q / int Q = rho/2 V0^2 (1-r)^2 int sin^3 / int sin
  // = rho/2 V0^2 (1-r)^2 (2/3) over (0, 1/2). Trapezoid with 1000 steps per ejection: tolerance 1e-5 relative.
  const double rho = 1.0, v0 = 300.0, eoa = 0.5, aortic_area = 2.0;
  const double r = orifice_ratio(eoa, aortic_area);
  const Waveform velocity = sampled_waveform(0.0, 1.0, 2000, [&](double t) { return v0 * std::sin(2 * pi * t); });
  Waveform flow = velocity;
  for (double& q : flow.values) q *= eoa;
  const Ejection ejection = find_ejection(flow);
  const double expected = 0.5 * rho * v0 * v0 * (1.0 - r) * (1.0 - r) * 2.0 / 3.0;
  const double fixed = flow_weighted_energy_loss(energy_loss_waveform(rho, velocity, r), flow, ejection);
  EXPECT_NEAR(fixed / expected, 1.0, 1e-5);
  // The time-varying form with a constant EOA(t) gives the same numbers (samples outside ejection
  // have EOA > 0 here too; EOA(t) <= 0 would give EL = 0 there).
  const Waveform area = sampled_waveform(0.0, 1.0, 2000, [&](double) { return eoa; });
  const double varying = flow_weighted_energy_loss(energy_loss_waveform(rho, velocity, area, aortic_area), flow, ejection);
  EXPECT_NEAR(varying, fixed, rounding * fixed);
}

TEST(EnergyLoss, PressureRecoveryIsCatheterMinusNet) {
  EXPECT_NEAR(pressure_recovery(60.0, 40.8), 19.2, rounding * 60.0);
}

}  // namespace
}  // namespace indices
