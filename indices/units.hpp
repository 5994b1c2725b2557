#pragma once
// Named constants and conversions between the simulation's CGS units (cm, g, s, dyn/cm^2; planar
// quantities per unit depth) and the clinical ones (mmHg, m/s, mL/s, cm^2). INDICES-REFERENCE A0,
// A2 (Gorlin's constant) and A7 (planar -> clinical areas by area fraction).
#include <cmath>
#include <numbers>

#include "indices/checks.hpp"

namespace indices::units {

// 1 mmHg = 133.322 Pa = 1333.22 dyn/cm^2.
inline constexpr double dyn_per_cm2_per_mmHg = 1333.22;
// 1 m/s = 100 cm/s.
inline constexpr double cm_per_s_per_m_per_s = 100.0;
// 1 mL = 1 cm^3, so a flow rate in cm^3/s is already in mL/s (a planar one in cm^2/s is "mL/s per cm").
inline constexpr double mL_per_cm3 = 1.0;
// 1 L/min = 1000/60 mL/s.
inline constexpr double mL_per_s_per_L_per_min = 1000.0 / 60.0;
// Gorlin's constant 44.3 = sqrt(2 * 980.7) (Torricelli with the head in cm of water; C = 1 aortic).
inline constexpr double gorlin_constant = 44.3;
// The clinical Bernoulli factor: Delta p [mmHg] = 4 V^2 [m/s] (= rho/2 for blood, rho ~ 1.06).
inline constexpr double clinical_bernoulli_factor = 4.0;
// Nominal aortic diameter used to map planar area fractions to cm^2 (A7: D_A = 2.5-3.0 cm; a stated
// choice, report it). Area pi D^2 / 4 = 4.909 cm^2.
inline constexpr double nominal_aortic_diameter_cm = 2.5;

// p [dyn/cm^2] -> [mmHg]: p / 1333.22.
constexpr double to_mmHg(double pressure) { return pressure / dyn_per_cm2_per_mmHg; }
// p [mmHg] -> [dyn/cm^2]: p * 1333.22.
constexpr double from_mmHg(double pressure_mmHg) { return pressure_mmHg * dyn_per_cm2_per_mmHg; }
// V [cm/s] -> [m/s]: V / 100.
constexpr double to_m_per_s(double velocity) { return velocity / cm_per_s_per_m_per_s; }
// V [m/s] -> [cm/s]: V * 100.
constexpr double to_cm_per_s(double velocity_m_per_s) { return velocity_m_per_s * cm_per_s_per_m_per_s; }
// Q [L/min] -> [mL/s]: Q * 1000/60.
constexpr double to_mL_per_s(double flow_rate_L_per_min) { return flow_rate_L_per_min * mL_per_s_per_L_per_min; }

// rho/2 V^2 in mmHg with rho [g/cm^3] and V [m/s]: rho/2 (100 V)^2 / 1333.22 (= 3.7503 V^2 at rho = 1).
inline double dynamic_pressure_mmHg(double rho, double velocity_m_per_s) {
  checks::require_positive("dynamic_pressure_mmHg", "rho", rho);
  const double velocity = to_cm_per_s(velocity_m_per_s);
  return to_mmHg(0.5 * rho * velocity * velocity);
}

// The ideal (discharge coefficient 1) Gorlin constant for mmHg: sqrt(2 * 1333.22 / rho) [(cm/s)/sqrt(mmHg)]
// (51.64 at rho = 1, 50.39 at rho = 1.05).
inline double ideal_gorlin_constant(double rho) {
  checks::require_positive("ideal_gorlin_constant", "rho", rho);
  return std::sqrt(2.0 * dyn_per_cm2_per_mmHg / rho);
}

// The discharge coefficient built into 44.3: 44.3 / sqrt(2 * 1333.22 / rho) [-] (0.858 at rho = 1).
inline double gorlin_discharge_coefficient(double rho) { return gorlin_constant / ideal_gorlin_constant(rho); }

// Area of a circle of diameter D: pi D^2 / 4 [cm^2].
inline double circular_area(double diameter) {
  checks::require_positive("circular_area", "diameter", diameter);
  return std::numbers::pi * diameter * diameter / 4.0;
}

// The nominal aortic area pi (2.5 cm)^2 / 4 = 4.909 cm^2 (A7; a stated choice).
inline double nominal_aortic_area_cm2() { return circular_area(nominal_aortic_diameter_cm); }

// Area fraction r = A / A_A of two planar widths (per unit depth, same unit) [-].
inline double area_fraction(double area, double aortic_area) {
  checks::require_positive("area_fraction", "aortic_area", aortic_area);
  checks::require_non_negative("area_fraction", "area", area);
  return area / aortic_area;
}

// Planar area -> clinical cm^2 by area fraction (A7): A_3D = (A / A_A) * A_A,3D [cm^2]. A width taken as a
// diameter is NOT consistent across the indices (SPEC §4) and is not offered.
inline double to_clinical_area_cm2(double planar_area, double planar_aortic_area, double aortic_area_cm2) {
  checks::require_positive("to_clinical_area_cm2", "aortic_area_cm2", aortic_area_cm2);
  return area_fraction(planar_area, planar_aortic_area) * aortic_area_cm2;
}

}  // namespace indices::units
