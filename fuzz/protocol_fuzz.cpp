// libFuzzer target over the protocol reader (docs/robustness.md). The reader's contract, for
// any bytes: either the protocol is accepted into a fully validated case list, or it is refused
// with a ProtocolError that names a JSON path (or, for the file as a whole, says why: its size,
// its JSON syntax, not an object) and gives a reason. Anything else is a finding: another
// exception escapes (libFuzzer reports it as a crash), a sanitizer report, a hang (-timeout) or
// memory past -rss_limit_mb.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "study/protocol.hpp"
#include "study/protocol_limits.hpp"

namespace {

[[noreturn]] void violated(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "reader contract violated: %s\n  %s\n", what.c_str(), detail.c_str());
  std::abort();
}

bool starts_with(const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; }

// An accepted protocol: every case resolved and valid (its canonical JSON reads back to the same
// configuration), names unique up to letter case, at most limits.max_cases of them, every check
// over cases that exist.
void check_accepted(const study::Protocol& p) {
  if (p.cases.empty()) violated("accepted with no case", p.name);
  if (p.cases.size() > static_cast<std::size_t>(study::ReaderLimits::max_cases_ceiling))
    violated("more cases than the ceiling", std::to_string(p.cases.size()));
  std::set<std::string> names;
  for (const auto& c : p.cases) {
    std::string lower = c.name;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (!names.insert(lower).second) violated("two cases of one folder name", c.name);
    if (c.name.empty() || c.name.find("..") != std::string::npos || c.name.find('/') != std::string::npos)
      violated("a case name that is not a folder name", c.name);
    try {
      if (study::config_from_json(c.resolved, "resolved") != c.config)
        violated("a resolved case reads back to another configuration", c.resolved.dump());
    } catch (const study::ProtocolError& e) {
      violated("a resolved case is refused when read back", e.what());
    }
  }
  for (const auto& check : p.checks) {
    if (check.cases.size() < 2) violated("a ranking over fewer than 2 cases", check.quantity);
    for (const auto& name : check.cases)
      if (!names.count([&] {
            std::string lower = name;
            for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
            return lower;
          }()))
        violated("a ranking over a case that does not exist", name);
  }
}

// A refusal names a path, or is about the file as a whole; it always has a reason.
void check_refused(const study::ProtocolError& e) {
  if (e.reason().empty()) violated("a refusal without a reason", e.what());
  if (!e.path().empty()) return;
  const std::string& r = e.reason();
  if (starts_with(r, "invalid JSON") || starts_with(r, "a protocol must be a JSON object") ||
      starts_with(r, "the file has "))
    return;
  violated("a refusal that names no path", e.what());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check_accepted(study::parse_protocol_text(text, "fuzz"));
  } catch (const study::ProtocolError& e) {
    check_refused(e);
  }
  return 0;
}
