#include "study/cycle_table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "contract/csv.hpp"
#include "contract/quantities.hpp"
#include "contract/records.hpp"
#include "study/case_indices.hpp"
#include "study/json_io.hpp"
#include "study/protocol.hpp"
#include "study/section_plan.hpp"
#include "study/to_engine.hpp"

namespace study {

namespace fs = std::filesystem;
using nlohmann::json;

std::string cycle_table_csv(const fs::path& folder) {
  for (const char* file : {"case.json", "sections.csv", "series.csv"})
    if (!fs::exists(folder / file))
      throw std::runtime_error((folder / file).string() + " does not exist (a complete case folder holds it)");
  const json case_json = read_json_file(folder / "case.json");
  const CaseConfig config = config_from_json(case_json.at("config"), (folder / "case.json").string());
  if (config.time.mode == TimeMode::steady) throw std::runtime_error(folder.string() + ": a steady case has no cycles");
  const contract::CsvTable sections = contract::read_csv(folder / "sections.csv");
  const contract::CsvTable series = contract::read_csv(folder / "series.csv");
  const SectionPlan plan = plan_sections(config);
  const double period = inlet_period(config);
  const double t_last = contract::column(series, &contract::StepRecord::t).back();
  const long cycles = std::lround(t_last / period);
  std::ostringstream out;
  out.precision(17);
  out << "cycle,t_end [s]";
  for (const contract::QuantityInfo& q : contract::kQuantities) out << ',' << q.key;
  out << '\n';
  // The sections are recorded from a cycle's start on (the first step when that is the first
  // cycle's): the cycles before are left out; any other failure is the configuration's or the
  // files', and is reported with its cycle.
  const auto& recorded_t = contract::column(sections, &contract::SectionRecord::t);
  if (recorded_t.empty()) throw std::runtime_error((folder / "sections.csv").string() + " holds no step");
  const double first_recorded = *std::min_element(recorded_t.begin(), recorded_t.end());
  for (long k = 1; k <= cycles; ++k) {
    if (first_recorded > (k - 1) * period + config.time.dt + 1e-9) continue;
    json indices;
    try {
      indices = compute_indices(config, plan, sections, series, k * period);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(folder.string() + ": cycle " + std::to_string(k) + ": " + e.what());
    }
    out << k << ',' << k * period;
    for (const contract::QuantityInfo& q : contract::kQuantities) {
      const json& v = indices.at("quantities").at(std::string(q.key)).at("value");
      out << ',';
      if (v.is_number()) out << v.get<double>();
      else out << "nan";
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace study
