#include "study/cycle_table.hpp"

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
  for (long k = 1; k <= cycles; ++k) {
    json indices;
    try {
      indices = compute_indices(config, plan, sections, series, k * period);
    } catch (const std::runtime_error&) {  // not recorded (before the recorded cycles) or no ejection
      continue;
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
