#pragma once
// The state of one study case (status.json "status", summary.json "status"):
//   running   the case was started and has not ended (a killed run resumes from its checkpoint)
//   complete  every file of the case is written and its indices computed
//   failed    the case ended with an error; status.json "reason" says why
//   missing   (summary only) the protocol lists the case but its folder holds no status
//   stale     (summary only) the folder holds another configuration's or code version's results
#include <optional>
#include <string_view>

namespace contract {

enum class CaseStatus { running, complete, failed, missing, stale };

std::string_view name(CaseStatus status);
// The status named `text`; empty for any other text.
std::optional<CaseStatus> parse_case_status(std::string_view text);

}  // namespace contract
