#include "study/cycle_period.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "study/case_indices.hpp"
#include "study/json_io.hpp"
#include "study/protocol.hpp"
#include "study/to_engine.hpp"

namespace study {

using nlohmann::json;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();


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
  bool two_pairs = false;
  if (n >= 4) {
    const double last = cycle_change(last_cycles[n - 3], last_cycles[n - 1]);
    const double before = cycle_change(last_cycles[n - 4], last_cycles[n - 2]);
    p.change_two_apart = larger(last, before);
    // Both pairs two apart must agree: one pair can agree by chance while the response still drifts.
    two_pairs = !std::isnan(last) && !std::isnan(before);
  }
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

json mean_over_cycles(std::span<const json> cycles) {
  if (cycles.size() < 2) throw std::invalid_argument("mean_over_cycles: fewer than two cycles");
  const json& last = cycles.back();
  const double count = static_cast<double>(cycles.size());
  const auto mean_of = [&](auto&& field_of) {
    double sum = 0;
    for (const json& c : cycles) sum += number_of(field_of(c));
    return number_or_null(sum / count);  // NaN (null) when any cycle's is null
  };
  json mean = last;
  // (Named copies of the keys: clang before 16 cannot capture a structured binding.)
  for (auto item : mean.at("quantities").items()) {
    const std::string key = item.key();
    json& entry = item.value();
    for (const char* field : {"value", "clinical", "minus", "plus"})
      if (entry.contains(field) && !entry[field].is_null())
        entry[field] = mean_of([&](const json& c) -> const json& { return c.at("quantities").at(key).at(field); });
    json values = json::array();
    for (const json& c : cycles) values.push_back(c.at("quantities").at(key).at("value"));
    entry["cycles"] = values;
  }
  for (const char* group : {"dimensionless", "energy_cycle"})
    for (auto item : mean.at(group).items()) {
      const std::string key = item.key();
      item.value() = mean_of([&](const json& c) -> const json& { return c.at(group).at(key); });
    }
  mean["severity"] = severity_of(mean.at("quantities"), mean.at("areas").at("ventricle").get<double>());
  mean["last_cycle"]["begin"] = cycles.front().at("last_cycle").at("begin");
  json& quality = mean.at("quality");
  for (const char* key : {"leakage_max", "energy_residual_max", "coupling_iterations_max", "multiplier_condition_max"}) {
    double worst = nan;
    for (const json& c : cycles) worst = larger(worst, number_of(c.at("quality").at(key)));
    quality[key] = number_or_null(worst);
  }
  quality["coupling_iterations_mean"] = mean_of([](const json& c) -> const json& { return c.at("quality").at("coupling_iterations_mean"); });
  for (const json& c : cycles)
    if (!c.at("quality").at("aorta_plateau").at("ok").get<bool>()) {
      quality["aorta_plateau"] = c.at("quality").at("aorta_plateau");
      break;
    }
  json warnings = json::array();
  for (std::size_t k = 0; k + 1 < cycles.size(); ++k) {
    const std::string when = "the cycle ending at t = " + detail::format_number(cycles[k].at("last_cycle").at("end").get<double>()) + " s: ";
    for (const json& w : cycles[k].at("quality").at("warnings")) warnings.push_back(when + w.get<std::string>());
  }
  for (const json& w : last.at("quality").at("warnings")) warnings.push_back(w);
  quality["warnings"] = warnings;
  return mean;
}

}  // namespace study
