#pragma once
// The study folder as the reports read it (docs/results.md "The study", schema_version 1):
// summary.json, protocol.json (optional), and per case status.json, case.json, indices.json,
// series.csv, axis.csv, profiles.csv/sections.csv (optional), fields.pvd. Throws ReportError
// naming the file when a required input is missing or malformed; a failed case needs only its
// summary entry.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "contract/case_status.hpp"
#include "contract/csv.hpp"
#include "reports/vtk.hpp"

namespace reports {

using Json = nlohmann::json;
using contract::CsvTable;

// Parses a JSON file; requires "schema_version": 1 when `versioned`.
Json load_json(const std::filesystem::path& file, bool versioned = true);

// Number at `key` (NaN when absent or null); throws ReportError naming `file` when it is not a number.
double json_number(const Json& j, const std::string& key, const std::filesystem::path& file);
std::string json_string(const Json& j, const std::string& key, const std::filesystem::path& file);
// Element k of the number array at `key` (NaN when absent, short or not a number): for entries a
// report shows but never needs (summary.json cases[].convergence).
double json_element(const Json& j, const std::string& key, std::size_t k);

struct CaseData {
  std::string name;
  double grade = 0;
  contract::CaseStatus status = contract::CaseStatus::missing;
  std::string reason;
  double runtime_s = 0;
  std::filesystem::path dir;  // absolute
  Json entry;                 // the summary.json entry
  bool complete() const { return status == contract::CaseStatus::complete; }
  // Complete cases only:
  std::filesystem::path indices_file;
  Json indices;
  Json status_json, case_json;
  std::optional<CsvTable> series, axis, sections, profiles;
  std::optional<CsvTable> reference_series;  // reference_series.csv: the body-fitted solution (reference.body_fitted)
  std::vector<PvdEntry> snapshots;  // fields.pvd, the entries whose file exists
  std::string snapshot_note;        // why some or all snapshots are not shown (no fields.pvd, files missing)
  // A quantity value (NaN when missing or null), from summary.json (indices.json fallback).
  double value(const std::string& key) const;
  // Its error bar (summary.json cases[].uncertainty, from a companion run); NaN when none.
  double uncertainty(const std::string& key) const;
  // The resolved value of a protocol key ("inlet.stroke_volume") from case.json; null when absent.
  Json config_value(const std::string& path) const;
  // A companion run (a coarse twin giving another case its error bars): not compared.
  bool companion() const { return entry.contains("companion_of"); }
  double clinical(const std::string& key) const;
  std::string unit(const std::string& key) const;
  std::string clinical_unit(const std::string& key) const;
};

struct StudyData {
  std::filesystem::path dir;
  std::filesystem::path summary_file;
  Json summary;
  std::optional<Json> protocol;  // protocol.json when present
  std::vector<CaseData> cases;
  std::string name, description, protocol_file, code_version;
  // The complete cases, companions excepted, by grade.
  std::vector<const CaseData*> complete_by_grade() const;
};

StudyData load_study(const std::filesystem::path& dir);

}  // namespace reports
