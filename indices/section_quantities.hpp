#pragma once
// Quantities of one section profile (SPEC §4 table): flow rate, mean pressure, peak velocity and
// the true jet area. Planar, per unit depth, on the FULL channel: the functions throw for a
// half-channel profile (mirror it first with indices::to_full_channel). Integrals are trapezoid
// rules on the samples; the forward-flow integrals also insert the zero crossings of the linear
// interpolant, so the clipped integrand is integrated piecewise linearly, not cut at a sample.
#include "indices/samples.hpp"

namespace indices {

struct SectionQuantities {
  double width = 0.0;              // y_high - y_low [cm]
  double flow_rate = 0.0;          // Q = int u_x dy [cm^2/s]
  double mean_velocity = 0.0;      // Q / width [cm/s]
  double mean_pressure = 0.0;      // int p dy / width [dyn/cm^2]
  double peak_velocity = 0.0;      // max u_x [cm/s]
  double forward_flow_rate = 0.0;  // int max(u_x, 0) dy [cm^2/s]
  double jet_area = 0.0;           // (int_{u>0} u_x dy)^2 / int_{u>0} u_x^2 dy [cm]; 0 without forward flow
};

// Checks a profile: >= 2 samples, y, ux, p of one size, y strictly increasing, finite values; and,
// when `require_full` is set, extent full. Throws std::invalid_argument naming the argument.
void validate_profile(const SectionProfile& profile, bool require_full = true);

// Q = int u_x dy, trapezoid [cm^2/s per unit depth].
double flow_rate(const SectionProfile& profile);

// p_mean = int p dy / (y_high - y_low), trapezoid [dyn/cm^2].
double mean_pressure(const SectionProfile& profile);

// V_max = max_i u_x(y_i) [cm/s] (the Doppler peak velocity of the section).
double peak_velocity(const SectionProfile& profile);

// A_jet = (int_{u>0} u_x dy)^2 / int_{u>0} u_x^2 dy [cm per unit depth]; 0 when no sample is forward.
double jet_area(const SectionProfile& profile);

// All of the above in one pass [units as in SectionQuantities].
SectionQuantities section_quantities(const SectionProfile& profile);

}  // namespace indices
