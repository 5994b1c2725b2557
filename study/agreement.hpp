#pragma once
// Does each index track the truth across a study (issue "where the indices fail" §3)? For every
// index that the protocol's checks name, over the graded cases and within each slice of them
// (the cases sharing one value of one factor: a flow level, an aorta size, a grade), the rank
// correlations with el_true, the discordant pairs (listed) and the fitted line. The factors are
// found from the resolved cases themselves: every protocol key whose value differs between them.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "study/protocol.hpp"
#include "study/ranking.hpp"

namespace study {

struct Factor {
  std::string path;                  // a resolved protocol key, e.g. "inlet.stroke_volume"
  std::vector<std::string> aliases;  // keys that vary with it case by case (derived values)
  std::vector<nlohmann::json> values;  // its distinct values, in first-seen case order
};

// The keys whose values differ among the given cases; keys that split the cases identically are
// merged into one factor (named after a swept parameter when one of them is, else the shortest).
std::vector<Factor> find_factors(const std::vector<const CaseSpec*>& cases, const nlohmann::json& source);

// summary.json "agreement" (docs/results.md). A pair is discordant when the truth separates the
// two cases beyond `tie` (relative) and the index orders them the other way beyond `tie`.
nlohmann::json agreement_json(const Protocol& protocol, const std::vector<CaseValues>& values, double tie = 0.01);

}  // namespace study
