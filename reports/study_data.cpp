#include "reports/study_data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <regex>

#include "reports/error.hpp"
#include "contract/atomic_file.hpp"
#include "contract/quantities.hpp"

namespace reports {

namespace fs = std::filesystem;

Json load_json(const fs::path& file, bool versioned) {
  const std::string text = contract::read_file(file);
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw ReportError(file.string() + ": malformed JSON: " + e.what());
  }
  if (!j.is_object()) throw ReportError(file.string() + ": expected a JSON object");
  if (versioned) {
    if (!j.contains("schema_version") || !j["schema_version"].is_number())
      throw ReportError(file.string() + ": no schema_version");
    if (static_cast<int>(j["schema_version"].get<double>()) != 1)
      throw ReportError(file.string() + ": schema_version " + j["schema_version"].dump() +
                        " is not supported (the reports read schema_version 1)");
  }
  return j;
}

double json_number(const Json& j, const std::string& key, const fs::path& file) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j[key].is_number()) throw ReportError(file.string() + ": '" + key + "' is not a number");
  return j[key].get<double>();
}

double json_element(const Json& j, const std::string& key, std::size_t k) {
  return j.is_object() && j.contains(key) && j[key].is_array() && j[key].size() > k && j[key][k].is_number()
             ? j[key][k].get<double>()
             : std::nan("");
}

std::string json_string(const Json& j, const std::string& key, const fs::path& file) {
  if (!j.is_object() || !j.contains(key) || j[key].is_null()) return "";
  if (!j[key].is_string()) throw ReportError(file.string() + ": '" + key + "' is not a string");
  return j[key].get<std::string>();
}

namespace {

double number_or_nan(const Json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

const Json* quantity_entry(const Json& indices, const std::string& key) {
  if (!indices.is_object() || !indices.contains("quantities")) return nullptr;
  const Json& q = indices["quantities"];
  if (!q.is_object() || !q.contains(key) || !q[key].is_object()) return nullptr;
  return &q[key];
}

}  // namespace

double CaseData::value(const std::string& key) const {
  if (entry.contains("quantities") && entry["quantities"].is_object() && entry["quantities"].contains(key))
    return number_or_nan(entry["quantities"][key]);
  if (const Json* q = quantity_entry(indices, key); q && q->contains("value")) return number_or_nan((*q)["value"]);
  return std::numeric_limits<double>::quiet_NaN();
}

double CaseData::uncertainty(const std::string& key) const {
  if (entry.contains("uncertainty") && entry["uncertainty"].is_object() && entry["uncertainty"].contains(key))
    return number_or_nan(entry["uncertainty"][key]);
  return std::numeric_limits<double>::quiet_NaN();
}

Json CaseData::config_value(const std::string& path) const {
  if (!case_json.is_object() || !case_json.contains("config")) return nullptr;
  const Json* at = &case_json["config"];
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t dot = std::min(path.find('.', begin), path.size());
    const std::string part = path.substr(begin, dot - begin);
    if (!at->is_object() || !at->contains(part)) return nullptr;
    at = &(*at)[part];
    begin = dot + 1;
  }
  return *at;
}

double CaseData::clinical(const std::string& key) const {
  if (entry.contains("clinical") && entry["clinical"].is_object() && entry["clinical"].contains(key))
    return number_or_nan(entry["clinical"][key]);
  if (const Json* q = quantity_entry(indices, key); q && q->contains("clinical")) return number_or_nan((*q)["clinical"]);
  return std::numeric_limits<double>::quiet_NaN();
}

std::string CaseData::unit(const std::string& key) const {
  if (const Json* q = quantity_entry(indices, key); q && q->contains("unit") && (*q)["unit"].is_string())
    return (*q)["unit"].get<std::string>();
  const contract::QuantityInfo* info = contract::find_quantity(key);
  return info ? std::string(info->unit) : "";
}

std::string CaseData::clinical_unit(const std::string& key) const {
  if (const Json* q = quantity_entry(indices, key); q && q->contains("clinical_unit") && (*q)["clinical_unit"].is_string())
    return (*q)["clinical_unit"].get<std::string>();
  const contract::QuantityInfo* info = contract::find_quantity(key);
  return info ? std::string(info->clinical) : "";
}

std::vector<const CaseData*> StudyData::complete_by_grade() const {
  std::vector<const CaseData*> out;
  for (const auto& c : cases)
    if (c.complete() && !c.companion()) out.push_back(&c);
  std::stable_sort(out.begin(), out.end(), [](const CaseData* a, const CaseData* b) { return a->grade < b->grade; });
  return out;
}

StudyData load_study(const fs::path& dir) {
  StudyData s;
  s.dir = dir;
  s.summary_file = dir / "summary.json";
  s.summary = load_json(s.summary_file);
  const fs::path& sf = s.summary_file;
  if (fs::exists(dir / "protocol.json")) s.protocol = load_json(dir / "protocol.json", false);
  if (!s.summary.contains("protocol") || !s.summary["protocol"].is_object())
    throw ReportError(sf.string() + ": no \"protocol\" object");
  s.name = json_string(s.summary["protocol"], "name", sf);
  s.description = json_string(s.summary["protocol"], "description", sf);
  s.protocol_file = json_string(s.summary["protocol"], "file", sf);
  s.code_version = json_string(s.summary, "code_version", sf);
  if (!s.summary.contains("cases") || !s.summary["cases"].is_array())
    throw ReportError(sf.string() + ": no \"cases\" array");
  static const std::regex case_name("^[A-Za-z0-9_.-]+$");
  for (const Json& e : s.summary["cases"]) {
    CaseData c;
    c.entry = e;
    c.name = json_string(e, "name", sf);
    if (!std::regex_match(c.name, case_name) || c.name[0] == '.')
      throw ReportError(sf.string() + ": bad case name '" + c.name + "' (expected [A-Za-z0-9_.-]+, not starting with '.')");
    c.grade = json_number(e, "grade", sf);
    const std::string status = json_string(e, "status", sf);
    const auto parsed = contract::parse_case_status(status);
    if (!parsed) throw ReportError(sf.string() + ": case " + c.name + ": bad status '" + status + "'");
    c.status = *parsed;
    c.reason = json_string(e, "reason", sf);
    c.runtime_s = json_number(e, "runtime_s", sf);
    std::string sub = json_string(e, "directory", sf);
    if (sub.empty()) sub = c.name;
    if (fs::path(sub).is_absolute() || sub.find("..") != std::string::npos)
      throw ReportError(sf.string() + ": case " + c.name + ": directory must be relative and inside the study");
    c.dir = dir / sub;
    if (fs::exists(c.dir / "status.json")) c.status_json = load_json(c.dir / "status.json");
    if (fs::exists(c.dir / "case.json")) c.case_json = load_json(c.dir / "case.json");
    if (c.complete()) {
      if (!fs::exists(c.dir / "status.json")) throw ReportError((c.dir / "status.json").string() + ": missing");
      c.indices_file = c.dir / "indices.json";
      c.indices = load_json(c.indices_file);
      c.series = contract::read_csv(c.dir / "series.csv");
      c.axis = contract::read_csv(c.dir / "axis.csv");
      if (fs::exists(c.dir / "sections.csv")) c.sections = contract::read_csv(c.dir / "sections.csv");
      if (fs::exists(c.dir / "profiles.csv")) c.profiles = contract::read_csv(c.dir / "profiles.csv");
      if (fs::exists(c.dir / "reference_series.csv"))
        c.reference_series = contract::read_csv(c.dir / "reference_series.csv");
      // The snapshots illustrate; a case folder without them (assembled from other runs, files
      // removed) still has its numbers: the page says what is missing instead of failing the report.
      if (!fs::exists(c.dir / "fields.pvd")) {
        c.snapshot_note = "This case folder has no fields.pvd: its field snapshots are not shown.";
      } else {
        std::vector<std::string> missing;
        for (auto& p : read_pvd(c.dir / "fields.pvd")) {
          if (fs::exists(p.file))
            c.snapshots.push_back(std::move(p));
          else
            missing.push_back(p.file.lexically_relative(c.dir).string());
        }
        if (!missing.empty()) {
          c.snapshot_note = "fields.pvd lists " + std::to_string(missing.size()) + " file" +
                            (missing.size() == 1 ? "" : "s") + " that the case folder does not hold (" + missing.front() +
                            (missing.size() > 1 ? ", ..." : "") + "): those snapshots, or their leaflet, are not shown.";
        }
      }
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

}  // namespace reports
