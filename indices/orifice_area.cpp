// Effective orifice areas (SPEC §4, INDICES-REFERENCE A2).
#include "indices/orifice_area.hpp"

#include <cmath>

#include "indices/checks.hpp"
#include "indices/units.hpp"

namespace indices {

double velocity_time_integral(const Waveform& velocity, const Ejection& ejection) {
  return ejection_integral(velocity, ejection);
}

double continuity_area(double ventricle_area, double ventricle_vti, double vena_contracta_vti) {
  checks::require_positive("continuity_area", "ventricle_area", ventricle_area);
  checks::require_positive("continuity_area", "ventricle_vti", ventricle_vti);
  checks::require_positive("continuity_area", "vena_contracta_vti", vena_contracta_vti);
  return ventricle_area * ventricle_vti / vena_contracta_vti;
}

double gorlin_area_cm2(double mean_flow_rate_mL_per_s, double mean_gradient_mmHg, double constant) {
  checks::require_positive("gorlin_area_cm2", "mean_flow_rate_mL_per_s", mean_flow_rate_mL_per_s);
  checks::require_positive("gorlin_area_cm2", "mean_gradient_mmHg", mean_gradient_mmHg);
  checks::require_positive("gorlin_area_cm2", "constant", constant);
  // sqrt of the mean gradient, not the mean of sqrt(dP(t)) (Gorlin & Gorlin 1951).
  return mean_flow_rate_mL_per_s / (constant * std::sqrt(mean_gradient_mmHg));
}

GorlinAreas gorlin_areas(double mean_flow_rate_mL_per_s, double mean_catheter_gradient_mmHg,
                         double mean_net_gradient_mmHg, double constant) {
  return {gorlin_area_cm2(mean_flow_rate_mL_per_s, mean_catheter_gradient_mmHg, constant),
          gorlin_area_cm2(mean_flow_rate_mL_per_s, mean_net_gradient_mmHg, constant)};
}

double true_jet_area(const Waveform& vena_contracta_jet_area, const Waveform& flow_rate, const Ejection& ejection) {
  return flow_weighted_mean(vena_contracta_jet_area, flow_rate, ejection);
}

}  // namespace indices
