#pragma once
// The ranking guard (issue "study driver" §5): for each check of a protocol, the ordering of a
// quantity across the grades of its cases, whether it is strictly monotone in the expected
// direction beyond the tie tolerance, and its Spearman rank correlation with the true energy
// loss el_true (reported, not gated).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "study/protocol.hpp"

namespace study {

struct CaseValues {
  std::string name;
  std::optional<double> grade;
  bool complete = false;
  std::map<std::string, double> quantities;  // NaN for undefined ones
  std::map<std::string, double> uncertainty;  // absolute error bars (from a companion run), when known
};

struct RankingResult {
  RankingCheck check;
  std::vector<std::string> cases;  // the check's complete cases, by grade
  std::vector<double> grades, values;
  bool monotone = false;
  std::optional<double> spearman_el_true;
  std::vector<std::string> broken;  // one line per broken adjacent pair, missing value or failed case
  // Adjacent pairs out of order by less than their combined error bars: not a broken ranking.
  std::vector<std::string> within_uncertainty;
};

RankingResult evaluate_ranking(const RankingCheck& check, const std::vector<CaseValues>& cases);

}  // namespace study
