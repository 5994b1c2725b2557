// Energy loss (Garcia 2000), ELCo and pressure recovery (Garcia 2003): INDICES-REFERENCE A3–A4.
#include "indices/energy_loss.hpp"

#include <string>

#include "indices/checks.hpp"
#include "indices/units.hpp"

namespace indices {
namespace {

void require_ratio(const char* function, double ratio) {
  if (!(ratio > 0.0 && ratio <= 1.0)) {
    checks::fail(function, "orifice_ratio", ratio, "r = EOA / A_A must lie in (0, 1]");
  }
}

}  // namespace

double orifice_ratio(double effective_orifice_area, double aortic_area) {
  checks::require_positive("orifice_ratio", "effective_orifice_area", effective_orifice_area);
  checks::require_positive("orifice_ratio", "aortic_area", aortic_area);
  if (effective_orifice_area > aortic_area) {
    checks::fail("orifice_ratio", "effective_orifice_area", effective_orifice_area,
                 "exceeds aortic_area = " + std::to_string(aortic_area));
  }
  return effective_orifice_area / aortic_area;
}

double energy_loss(double rho, double vena_contracta_velocity, double orifice_ratio) {
  checks::require_positive("energy_loss", "rho", rho);
  checks::require_finite("energy_loss", "vena_contracta_velocity", vena_contracta_velocity);
  require_ratio("energy_loss", orifice_ratio);
  const double loss_factor = (1.0 - orifice_ratio) * (1.0 - orifice_ratio);
  return 0.5 * rho * vena_contracta_velocity * vena_contracta_velocity * loss_factor;
}

double energy_loss_mmHg(double vena_contracta_velocity_m_per_s, double orifice_ratio) {
  checks::require_finite("energy_loss_mmHg", "vena_contracta_velocity_m_per_s", vena_contracta_velocity_m_per_s);
  require_ratio("energy_loss_mmHg", orifice_ratio);
  const double v = vena_contracta_velocity_m_per_s;
  return units::clinical_bernoulli_factor * v * v * (1.0 - orifice_ratio) * (1.0 - orifice_ratio);
}

double energy_loss_from_flow_mmHg(double flow_rate_mL_per_s, double eoa_cm2, double aortic_area_cm2) {
  checks::require_finite("energy_loss_from_flow_mmHg", "flow_rate_mL_per_s", flow_rate_mL_per_s);
  const double ratio = orifice_ratio(eoa_cm2, aortic_area_cm2);
  // Q [mL/s] / EOA [cm^2] is a velocity in cm/s; to m/s for the clinical 4 V^2: the 1e-4 on V^2.
  const double velocity_m_per_s = units::to_m_per_s(flow_rate_mL_per_s / eoa_cm2);
  return energy_loss_mmHg(velocity_m_per_s, ratio);
}

Waveform energy_loss_waveform(double rho, const Waveform& vena_contracta_velocity, double orifice_ratio) {
  validate_waveform(vena_contracta_velocity, "vena_contracta_velocity");
  Waveform result = vena_contracta_velocity;
  for (double& v : result.values) v = energy_loss(rho, v, orifice_ratio);
  return result;
}

Waveform energy_loss_waveform(double rho, const Waveform& vena_contracta_velocity,
                              const Waveform& effective_orifice_area, double aortic_area) {
  validate_waveform(vena_contracta_velocity, "vena_contracta_velocity");
  validate_waveform(effective_orifice_area, "effective_orifice_area");
  checks::require_same_size("energy_loss_waveform", "effective_orifice_area.t", effective_orifice_area.t.size(),
                            "vena_contracta_velocity.t", vena_contracta_velocity.t.size());
  checks::require_positive("energy_loss_waveform", "aortic_area", aortic_area);
  Waveform result = vena_contracta_velocity;
  for (std::size_t i = 0; i < result.values.size(); ++i) {
    if (effective_orifice_area.t[i] != vena_contracta_velocity.t[i]) {
      checks::fail("energy_loss_waveform", checks::indexed("effective_orifice_area.t", i),
                   effective_orifice_area.t[i],
                   "must equal vena_contracta_velocity.t[i] = " + std::to_string(vena_contracta_velocity.t[i]));
    }
    const double area = effective_orifice_area.values[i];
    // No forward jet (A_jet = 0, outside ejection): no jet loss to count.
    result.values[i] = area > 0.0 ? energy_loss(rho, vena_contracta_velocity.values[i], orifice_ratio(area, aortic_area))
                                  : 0.0;
  }
  return result;
}

double flow_weighted_energy_loss(const Waveform& energy_loss, const Waveform& flow_rate, const Ejection& ejection) {
  return flow_weighted_mean(energy_loss, flow_rate, ejection);
}

double energy_loss_coefficient(double effective_orifice_area, double aortic_area) {
  checks::require_positive("energy_loss_coefficient", "effective_orifice_area", effective_orifice_area);
  checks::require_positive("energy_loss_coefficient", "aortic_area", aortic_area);
  if (!(effective_orifice_area < aortic_area)) {
    checks::fail("energy_loss_coefficient", "effective_orifice_area", effective_orifice_area,
                 "must be below aortic_area = " + std::to_string(aortic_area) + " (ELCo diverges as EOA -> A_A)");
  }
  return effective_orifice_area * aortic_area / (aortic_area - effective_orifice_area);
}

double pressure_recovery(double catheter_gradient, double net_gradient) {
  checks::require_finite("pressure_recovery", "catheter_gradient", catheter_gradient);
  checks::require_finite("pressure_recovery", "net_gradient", net_gradient);
  return catheter_gradient - net_gradient;
}

double pressure_recovery_theory(double rho, double vena_contracta_velocity, double orifice_ratio) {
  checks::require_positive("pressure_recovery_theory", "rho", rho);
  checks::require_finite("pressure_recovery_theory", "vena_contracta_velocity", vena_contracta_velocity);
  require_ratio("pressure_recovery_theory", orifice_ratio);
  return rho * vena_contracta_velocity * vena_contracta_velocity * orifice_ratio * (1.0 - orifice_ratio);
}

double pressure_recovery_theory_mmHg(double vena_contracta_velocity_m_per_s, double orifice_ratio) {
  checks::require_finite("pressure_recovery_theory_mmHg", "vena_contracta_velocity_m_per_s",
                         vena_contracta_velocity_m_per_s);
  require_ratio("pressure_recovery_theory_mmHg", orifice_ratio);
  const double v = vena_contracta_velocity_m_per_s;
  return units::clinical_bernoulli_factor * v * v * 2.0 * orifice_ratio * (1.0 - orifice_ratio);
}

}  // namespace indices
