#pragma once
// Severity classes of the paper (SPEC §4, INDICES-REFERENCE A6): TPG > 20 mmHg significant,
// > 50 mmHg severe; EOA > 1.5 cm^2 mild, 1-1.5 moderate, <= 1 severe. They apply only at
// physiological scale: when the peak jet velocity is below 1 m/s the class is not_applicable
// with the reason (the paper's own case peaks near 0.3 m/s, gradients below 0.4 mmHg).
#include <string>

namespace indices {

inline constexpr double significant_gradient_mmHg = 20.0;
inline constexpr double severe_gradient_mmHg = 50.0;
inline constexpr double mild_area_cm2 = 1.5;    // EOA above: mild
inline constexpr double severe_area_cm2 = 1.0;  // EOA at or below: severe
inline constexpr double minimum_jet_velocity_m_per_s = 1.0;

enum class GradientClass { not_applicable, not_significant, significant, severe };
enum class AreaClass { not_applicable, mild, moderate, severe };

struct GradientSeverity {
  GradientClass grade = GradientClass::not_applicable;
  std::string reason;  // empty when a class applies
};

struct AreaSeverity {
  AreaClass grade = AreaClass::not_applicable;
  std::string reason;  // empty when a class applies
};

// TPG [mmHg] -> not significant (<= 20) / significant (20, 50] / severe (> 50); not_applicable when
// the peak jet velocity [m/s] is below 1 m/s. Throws for a non-finite gradient or a negative velocity.
GradientSeverity classify_gradient(double tpg_mmHg, double peak_jet_velocity_m_per_s);

// EOA [cm^2, clinical, e.g. units::to_clinical_area_cm2] -> mild (> 1.5) / moderate (1, 1.5] /
// severe (<= 1); not_applicable below 1 m/s. Throws for a non-positive area or a negative velocity.
AreaSeverity classify_area(double eoa_cm2, double peak_jet_velocity_m_per_s);

// Scale-free classes, dimensionless, so they apply at any scale (the paper's case too): the
// Doppler velocity index DVI = V_LVOT / V_jet, EACVI/ASE 2017 (Baumgartner, JASE 30:372;
// INDICES-REFERENCE A6, [V]): mild > 0.50, moderate [0.25, 0.50], severe < 0.25. By continuity
// the effective area ratio EOA / A_LVOT is the same number, and takes the same bands.
inline constexpr double mild_velocity_ratio = 0.50;    // above: mild
inline constexpr double severe_velocity_ratio = 0.25;  // below: severe
// A velocity (or area) ratio in (0, inf) -> mild / moderate / severe (never n/a). Throws for a
// non-positive or non-finite ratio.
AreaSeverity classify_velocity_ratio(double ratio);

// "n/a", "not significant", "significant", "severe".
std::string to_string(GradientClass grade);
// "n/a", "mild", "moderate", "severe".
std::string to_string(AreaClass grade);

}  // namespace indices
