#include "contract/case_status.hpp"

#include <array>
#include <utility>

namespace contract {

namespace {

constexpr std::array<std::pair<CaseStatus, std::string_view>, 5> kNames{{{CaseStatus::running, "running"},
                                                                          {CaseStatus::complete, "complete"},
                                                                          {CaseStatus::failed, "failed"},
                                                                          {CaseStatus::missing, "missing"},
                                                                          {CaseStatus::stale, "stale"}}};

}  // namespace

std::string_view name(CaseStatus status) {
  for (const auto& [s, n] : kNames)
    if (s == status) return n;
  return "unknown";
}

std::optional<CaseStatus> parse_case_status(std::string_view text) {
  for (const auto& [s, n] : kNames)
    if (n == text) return s;
  return std::nullopt;
}

}  // namespace contract
