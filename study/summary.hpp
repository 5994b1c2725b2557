#pragma once
// summary.json and summary.csv of a study (docs/results.md): one entry per case with every
// quantity, severity class, quality flag and its runtime, the rankings and the guard verdict.
// Built from the case folders alone, so `study report` and a rerun see the same summary.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/protocol.hpp"
#include "study/ranking.hpp"

namespace study {

struct StudySummary {
  nlohmann::json json;
  std::vector<RankingResult> rankings;
  bool all_complete = true;
  bool guard_passed = true;
};

// Reads <output>/<case>/status.json and indices.json of every case of the protocol.
StudySummary summarise_study(const Protocol& protocol, const std::filesystem::path& protocol_file,
                             const std::filesystem::path& output);
// Writes summary.json and summary.csv atomically.
void write_summary(const StudySummary& summary, const std::filesystem::path& output);

}  // namespace study
