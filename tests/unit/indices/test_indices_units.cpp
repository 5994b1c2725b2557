// Constants and conversions of indices/units.hpp against INDICES-REFERENCE A0, A2 and A7.
#include <gtest/gtest.h>

#include <cmath>

#include "indices/units.hpp"

namespace indices {
namespace {

// Exact arithmetic on O(1-1e5) values: rounding only.
constexpr double rounding = 1e-12;

TEST(UnitsTest, PressureAndVelocityConversionsRoundTrip) {
  EXPECT_NEAR(units::to_mmHg(1333.22), 1.0, rounding);
  EXPECT_NEAR(units::from_mmHg(units::to_mmHg(500.0)), 500.0, 1e-9);
  EXPECT_NEAR(units::to_mmHg(500.0), 0.375032, 1e-6);  // SPEC §4: p0 = 500 dyn/cm^2 = 0.375 mmHg
  EXPECT_DOUBLE_EQ(units::to_m_per_s(32.0), 0.32);
  EXPECT_DOUBLE_EQ(units::to_cm_per_s(1.5), 150.0);
  EXPECT_NEAR(units::to_mL_per_s(1.0), 16.667, 5e-4);  // A0: 1 L/min = 16.667 mL/s (stated to 5 digits)
}

TEST(UnitsTest, DynamicPressureIs3Point7503VSquaredAtUnitDensity) {
  // A0 states 3.7503 (5 digits) for rho = 1 and 3.975 for rho = 1.06: tolerance half a last digit.
  EXPECT_NEAR(units::dynamic_pressure_mmHg(1.0, 1.0), 3.7503, 5e-5);
  EXPECT_NEAR(units::dynamic_pressure_mmHg(1.06, 1.0), 3.975, 5e-4);
  EXPECT_NEAR(units::dynamic_pressure_mmHg(1.0, 2.0), 4.0 * units::dynamic_pressure_mmHg(1.0, 1.0), rounding);
  // The clinical 4 V^2 reads 6.7 % high at rho = 1 (A0: 4 / 3.7503 = 1.0666).
  const double excess = units::clinical_bernoulli_factor / units::dynamic_pressure_mmHg(1.0, 1.0) - 1.0;
  EXPECT_NEAR(excess, 0.0666, 5e-4);
}

TEST(UnitsTest, GorlinConstantCarriesDischargeCoefficient) {
  // A2: ideal sqrt(2 * 1333.22 / rho) = 51.64 (rho = 1), 50.39 (rho = 1.05); 44.3 / ideal = 0.858 / 0.879.
  // Tolerances: half a unit of the last stated digit.
  EXPECT_NEAR(units::ideal_gorlin_constant(1.0), 51.64, 5e-3);
  EXPECT_NEAR(units::ideal_gorlin_constant(1.05), 50.39, 5e-3);
  EXPECT_NEAR(units::gorlin_discharge_coefficient(1.0), 0.858, 5e-4);
  EXPECT_NEAR(units::gorlin_discharge_coefficient(1.05), 0.879, 5e-4);
  // 44.3 = sqrt(2 g) = 44.29 in cm of water, rounded to 3 digits: tolerance half a last digit.
  EXPECT_NEAR(units::gorlin_constant, std::sqrt(2.0 * 980.7), 0.05);
}

TEST(UnitsTest, AreaFractionMapping) {
  // A7: D_A = 2.5 cm -> 4.909 cm^2 (3.0 cm -> 7.07 cm^2); EOA_3D = r A_A,3D.
  EXPECT_NEAR(units::nominal_aortic_area_cm2(), 4.9087, 1e-4);
  EXPECT_NEAR(units::circular_area(3.0), 7.0686, 1e-4);
  // A planar jet of width 0.5 in an aorta of width 2 (r = 0.25) is a quarter of the clinical area.
  EXPECT_NEAR(units::area_fraction(0.5, 2.0), 0.25, rounding);
  EXPECT_NEAR(units::to_clinical_area_cm2(0.5, 2.0, 4.0), 1.0, rounding);
  EXPECT_THROW(units::to_clinical_area_cm2(0.5, 0.0, 4.0), std::invalid_argument);
  EXPECT_THROW(units::to_clinical_area_cm2(0.5, 2.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace indices
