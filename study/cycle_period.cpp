#include "study/cycle_period.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "study/case_indices.hpp"
#include "study/to_engine.hpp"

namespace study {

using nlohmann::json;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double as_number(const json& v) { return v.is_number() ? v.get<double>() : nan; }
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The larger of two changes, NaN only when both are.
double larger(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return std::max(a, b);
}

}  // namespace

CyclePeriod assess_period(std::span<const json> last_cycles, double tolerance) {
  CyclePeriod p;
  const std::size_t n = last_cycles.size();
  if (n >= 2) p.change_one_apart = cycle_change(last_cycles[n - 2], last_cycles[n - 1]);
  if (n >= 4)
    p.change_two_apart = larger(cycle_change(last_cycles[n - 3], last_cycles[n - 1]),
                                cycle_change(last_cycles[n - 4], last_cycles[n - 2]));
  // Both pairs two apart must agree: one pair can agree by chance while the response still drifts.
  const bool two_pairs = n >= 4 && !std::isnan(cycle_change(last_cycles[n - 3], last_cycles[n - 1])) &&
                         !std::isnan(cycle_change(last_cycles[n - 4], last_cycles[n - 2]));
  if (!std::isnan(p.change_one_apart) && p.change_one_apart <= tolerance) p.cycles = 1;
  else if (two_pairs && p.change_two_apart <= tolerance) p.cycles = 2;
  return p;
}

std::vector<json> last_cycles_indices(const CaseConfig& config, const SectionPlan& plan, const contract::CsvTable& sections,
                                      const contract::CsvTable& series, double t_end, int count) {
  const double period = inlet_period(config);
  std::vector<json> cycles;
  for (int j = 0; j < count; ++j) {
    const double end = t_end - j * period;
    if (end - period < -1e-9) break;
    try {
      cycles.push_back(compute_indices(config, plan, sections, series, end));
    } catch (const std::runtime_error&) {  // not recorded, or no ejection: the chain ends here
      break;
    }
  }
  std::reverse(cycles.begin(), cycles.end());
  return cycles;
}

json mean_over_two_cycles(const json& previous, const json& last) {
  json mean = last;
  const auto average = [](const json& a, const json& b) { return number(0.5 * (as_number(a) + as_number(b))); };
  for (auto& [key, entry] : mean.at("quantities").items()) {
    const json& before = previous.at("quantities").at(key);
    for (const char* field : {"value", "clinical", "minus", "plus"})
      if (entry.contains(field) && !entry[field].is_null()) entry[field] = average(before.at(field), entry[field]);
    entry["cycles"] = json::array({before.at("value"), last.at("quantities").at(key).at("value")});
  }
  for (const char* group : {"dimensionless", "energy_cycle"})
    for (auto& [key, v] : mean.at(group).items()) v = average(previous.at(group).at(key), v);
  mean["severity"] = severity_of(mean.at("quantities"), mean.at("areas").at("ventricle").get<double>());
  mean["last_cycle"]["begin"] = previous.at("last_cycle").at("begin");
  json& quality = mean.at("quality");
  const json& earlier = previous.at("quality");
  for (const char* key : {"leakage_max", "energy_residual_max", "coupling_iterations_max", "multiplier_condition_max"})
    quality[key] = number(larger(as_number(earlier.at(key)), as_number(quality.at(key))));
  quality["coupling_iterations_mean"] = average(earlier.at("coupling_iterations_mean"), quality.at("coupling_iterations_mean"));
  if (!earlier.at("aorta_plateau").at("ok").get<bool>()) quality["aorta_plateau"] = earlier.at("aorta_plateau");
  json warnings = json::array();
  for (const json& w : earlier.at("warnings")) warnings.push_back("cycle before the last: " + w.get<std::string>());
  for (const json& w : quality.at("warnings")) warnings.push_back(w);
  quality["warnings"] = warnings;
  return mean;
}

}  // namespace study
