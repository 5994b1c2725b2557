#include "study/section_plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/run/case_input.hpp"

namespace study {

namespace {

// The most open angle the leaflet takes [deg].
double most_open_deg(const ValveConfig& v) {
  switch (v.mode) {
    case ValveMode::fixed: return v.fixed_deg;
    case ValveMode::prescribed: return *std::min_element(v.prescribed_deg.begin(), v.prescribed_deg.end());
    default: return v.block_deg;
  }
}

// Rounded to 1e-9 cm so that sections computed two ways (e.g. A + shift and a candidate) coincide.
double snap(double x) { return std::round(x * 1e9) / 1e9; }

}  // namespace

int nearest_candidate(const SectionPlan& plan, double x) {
  int best = plan.candidates.front();
  for (int c : plan.candidates)
    if (std::abs(plan.x[c] - x) < std::abs(plan.x[best] - x)) best = c;
  return best;
}

std::vector<int> candidates_up_to(const SectionPlan& plan, double x) {
  std::vector<int> up_to;
  for (int c : plan.candidates)
    if (plan.x[c] <= x + 1e-12) up_to.push_back(c);
  return up_to;
}

int find_section(const SectionPlan& plan, double x) {
  for (std::size_t i = 0; i < plan.x.size(); ++i)
    if (std::abs(plan.x[i] - x) <= 1e-12 * std::max(1.0, std::abs(x))) return static_cast<int>(i);
  return -1;
}

SectionPlan plan_sections(const CaseConfig& config) {
  const double length = config.geometry.length;
  const SectionsConfig& s = config.sections;
  const ValveConfig& v = config.valve;
  SectionPlan plan;
  plan.shift = 0.25 * v.length;
  const bool has_valve = v.mode != ValveMode::none;
  plan.open_tip_x = has_valve ? v.hinge_x + v.length * std::cos(most_open_deg(v) * std::numbers::pi / 180.0) : v.hinge_x;
  // Clipped to the open domain: a section on the inlet or outlet boundary is still inside the
  // mesh, but keep a small margin so that shifted sections stay distinct.
  const auto clip = [length](double x) { return std::clamp(x, 0.0, length); };
  const double valve_x = clip(engine::valve_section_x(v.hinge_x, config.mesh.h));  // the engine's Q_valve
  std::vector<double> xs{snap(s.ventricle_x),
                         snap(clip(s.ventricle_x - plan.shift)),
                         snap(clip(s.ventricle_x + plan.shift)),
                         snap(s.aorta_x),
                         snap(clip(s.aorta_x - plan.shift)),
                         snap(clip(s.aorta_x + plan.shift)),
                         snap(valve_x)};
  if (s.doppler_x) xs.push_back(snap(*s.doppler_x));
  std::vector<double> candidates;
  for (int k = 0;; ++k) {
    const double x = snap(plan.open_tip_x + k * s.spacing);
    if (x > length) break;
    candidates.push_back(x);
  }
  xs.insert(xs.end(), candidates.begin(), candidates.end());
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  plan.x = xs;
  plan.ventricle = find_section(plan, snap(s.ventricle_x));
  plan.ventricle_minus = find_section(plan, snap(clip(s.ventricle_x - plan.shift)));
  plan.ventricle_plus = find_section(plan, snap(clip(s.ventricle_x + plan.shift)));
  plan.aorta = find_section(plan, snap(s.aorta_x));
  plan.aorta_minus = find_section(plan, snap(clip(s.aorta_x - plan.shift)));
  plan.aorta_plus = find_section(plan, snap(clip(s.aorta_x + plan.shift)));
  plan.valve = find_section(plan, snap(valve_x));
  if (s.doppler_x) plan.doppler = find_section(plan, snap(*s.doppler_x));
  for (double x : candidates) plan.candidates.push_back(find_section(plan, x));
  return plan;
}

}  // namespace study
