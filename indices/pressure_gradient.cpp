// Transvalvular pressure gradients (SPEC §4, INDICES-REFERENCE A0–A1).
#include "indices/pressure_gradient.hpp"

#include <string>

#include "indices/checks.hpp"
#include "indices/units.hpp"

namespace indices {

Waveform catheter_gradient(const Waveform& ventricle_pressure, const Waveform& vena_contracta_pressure) {
  return difference(ventricle_pressure, vena_contracta_pressure);
}

Waveform net_gradient(const Waveform& ventricle_pressure, const Waveform& aorta_pressure) {
  return difference(ventricle_pressure, aorta_pressure);
}

Waveform doppler_gradient(double rho, const Waveform& ventricle_peak_velocity,
                          const Waveform& vena_contracta_peak_velocity) {
  checks::require_positive("doppler_gradient", "rho", rho);
  // rho/2 (V_VC^2 - V_V^2) = (rho/2 V_VC^2) - (rho/2 V_V^2), sample by sample.
  Waveform vena_contracta = vena_contracta_peak_velocity, ventricle = ventricle_peak_velocity;
  for (double& v : vena_contracta.values) v = 0.5 * rho * v * v;
  for (double& v : ventricle.values) v = 0.5 * rho * v * v;
  return difference(vena_contracta, ventricle);
}

Waveform simplified_doppler_gradient_mmHg(const Waveform& vena_contracta_peak_velocity) {
  validate_waveform(vena_contracta_peak_velocity, "vena_contracta_peak_velocity");
  Waveform gradient = vena_contracta_peak_velocity;
  for (double& v : gradient.values) {
    const double velocity_m_per_s = units::to_m_per_s(v);
    v = units::clinical_bernoulli_factor * velocity_m_per_s * velocity_m_per_s;
  }
  return gradient;
}

Waveform to_mmHg(const Waveform& pressure) {
  validate_waveform(pressure, "pressure");
  Waveform result = pressure;
  for (double& v : result.values) v = units::to_mmHg(v);
  return result;
}

PressureGradients pressure_gradients(const GradientInputs& inputs, const Ejection& ejection) {
  PressureGradients result;
  result.tpg_catheter_mmHg = ejection_mean_and_peak(
      to_mmHg(catheter_gradient(inputs.ventricle_pressure, inputs.vena_contracta_pressure)), ejection);
  result.tpg_net_mmHg =
      ejection_mean_and_peak(to_mmHg(net_gradient(inputs.ventricle_pressure, inputs.aorta_pressure)), ejection);
  result.tpg_doppler_mmHg = ejection_mean_and_peak(
      to_mmHg(doppler_gradient(inputs.rho, inputs.ventricle_peak_velocity, inputs.vena_contracta_peak_velocity)),
      ejection);
  result.tpg_doppler_simplified_mmHg =
      ejection_mean_and_peak(simplified_doppler_gradient_mmHg(inputs.vena_contracta_peak_velocity), ejection);
  return result;
}

}  // namespace indices
