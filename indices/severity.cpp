// The paper's severity classes (SPEC §4), applicable only at physiological jet velocities.
#include "indices/severity.hpp"

#include <sstream>

#include "indices/checks.hpp"

namespace indices {
namespace {

// Empty when the scale is physiological, else the reason the classes do not apply.
std::string scale_reason(const char* function, double peak_jet_velocity_m_per_s) {
  checks::require_non_negative(function, "peak_jet_velocity_m_per_s", peak_jet_velocity_m_per_s);
  if (peak_jet_velocity_m_per_s >= minimum_jet_velocity_m_per_s) return {};
  std::ostringstream reason;
  reason << "peak jet velocity " << peak_jet_velocity_m_per_s << " m/s is below " << minimum_jet_velocity_m_per_s
         << " m/s: the clinical thresholds (mmHg, cm^2) do not apply at this scale";
  return reason.str();
}

}  // namespace

GradientSeverity classify_gradient(double tpg_mmHg, double peak_jet_velocity_m_per_s) {
  checks::require_finite("classify_gradient", "tpg_mmHg", tpg_mmHg);
  GradientSeverity result;
  result.reason = scale_reason("classify_gradient", peak_jet_velocity_m_per_s);
  if (!result.reason.empty()) return result;
  if (tpg_mmHg > severe_gradient_mmHg) {
    result.grade = GradientClass::severe;
  } else if (tpg_mmHg > significant_gradient_mmHg) {
    result.grade = GradientClass::significant;
  } else {
    result.grade = GradientClass::not_significant;
  }
  return result;
}

AreaSeverity classify_area(double eoa_cm2, double peak_jet_velocity_m_per_s) {
  checks::require_positive("classify_area", "eoa_cm2", eoa_cm2);
  AreaSeverity result;
  result.reason = scale_reason("classify_area", peak_jet_velocity_m_per_s);
  if (!result.reason.empty()) return result;
  if (eoa_cm2 > mild_area_cm2) {
    result.grade = AreaClass::mild;
  } else if (eoa_cm2 > severe_area_cm2) {
    result.grade = AreaClass::moderate;
  } else {
    result.grade = AreaClass::severe;
  }
  return result;
}

AreaSeverity classify_velocity_ratio(double ratio) {
  checks::require_positive("classify_velocity_ratio", "ratio", ratio);
  AreaSeverity result;
  if (ratio > mild_velocity_ratio) {
    result.grade = AreaClass::mild;
  } else if (ratio >= severe_velocity_ratio) {
    result.grade = AreaClass::moderate;
  } else {
    result.grade = AreaClass::severe;
  }
  return result;
}

std::string to_string(GradientClass grade) {
  switch (grade) {
    case GradientClass::not_applicable: return "n/a";
    case GradientClass::not_significant: return "not significant";
    case GradientClass::significant: return "significant";
    case GradientClass::severe: return "severe";
  }
  return "n/a";
}

std::string to_string(AreaClass grade) {
  switch (grade) {
    case AreaClass::not_applicable: return "n/a";
    case AreaClass::mild: return "mild";
    case AreaClass::moderate: return "moderate";
    case AreaClass::severe: return "severe";
  }
  return "n/a";
}

}  // namespace indices
