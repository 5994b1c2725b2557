#pragma once
// The period of a case's response, in inlet cycles, from the indices of its last cycles, and its
// indices over that period. A response can settle on a period of two inlet cycles (a subharmonic:
// the default study's 20 deg case, docs/performance.md "The default study"): its cycles alternate,
// so no cycle agrees with the one before, but each agrees with the one two before. One cycle's
// indices do not represent such a response; the mean of its two cycles' does (and of more, for a
// response that drifts from pair to pair: time.average_cycles).
#include <limits>
#include <span>
#include <vector>

#include <nlohmann/json.hpp>

#include "contract/csv.hpp"
#include "study/case_config.hpp"
#include "study/section_plan.hpp"

namespace study {

struct CyclePeriod {
  // cycle_change between the last cycle and the one before (NaN: fewer than two cycles).
  double change_one_apart = std::numeric_limits<double>::quiet_NaN();
  // The larger cycle_change of (k - 2, k) and (k - 3, k - 1), k the last cycle (NaN: fewer than four).
  double change_two_apart = std::numeric_limits<double>::quiet_NaN();
  // 1 when the one-apart change is within the tolerance, else 2 when the two-apart one is, else 0.
  int cycles = 0;
};

// `last_cycles`: the indices.json of consecutive cycles, oldest first, the last one last.
CyclePeriod assess_period(std::span<const nlohmann::json> last_cycles, double tolerance);

// The indices.json of up to `count` consecutive cycles ending at t_end, oldest first: fewer when
// an earlier cycle is not recorded or has no ejection (compute_indices throws for it).
std::vector<nlohmann::json> last_cycles_indices(const CaseConfig& config, const SectionPlan& plan,
                                                const contract::CsvTable& sections, const contract::CsvTable& series,
                                                double t_end, int count);

// The indices over several consecutive cycles (oldest first, at least two): every number of
// quantities (value, clinical, minus, plus), dimensionless and energy_cycle is the mean of the
// cycles' (null if any is), each quantity lists the cycles' values under "cycles"; severity is
// reclassified from the means; last_cycle spans them all; quality takes the worst (the largest
// maxima, a failed plateau check, every warning, an earlier cycle's named by its end time);
// sections, ejection and peak_flow_time are the last cycle's.
nlohmann::json mean_over_cycles(std::span<const nlohmann::json> cycles);

}  // namespace study
