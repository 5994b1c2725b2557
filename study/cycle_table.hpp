#pragma once
// `study cycles CASE_FOLDER`: the indices of every recorded cycle of a case, one CSV row per
// cycle, from its files (case.json, sections.csv, series.csv). For reading how a case settles, or
// fails to (docs/performance.md "The default study over its period"): a response that alternates
// or drifts from cycle to cycle shows here before any mean hides it.
#include <filesystem>
#include <string>

namespace study {

// Header "cycle,t_end [s],<KEY>..." (the keys of contract/quantities.hpp, their values in the
// units of indices.json); one row per cycle whose sections were recorded and that has an
// ejection, oldest first. Throws std::runtime_error naming a missing or unreadable file.
std::string cycle_table_csv(const std::filesystem::path& case_folder);

}  // namespace study
