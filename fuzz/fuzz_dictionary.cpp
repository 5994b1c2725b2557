// Writes the libFuzzer dictionary of the protocol format to stdout, from the schema table: every
// section, key and "section.key" path (sweep parameters), every choice value, the top-level,
// case, sweep and check keys, and the quantity keys of the ranking checks. Each entry is a JSON
// string token ("\"valve\""), so a mutation inserts a whole key where the fuzzer splices it.
#include <cstdio>
#include <set>
#include <string>

#include "contract/quantities.hpp"
#include "study/schema.hpp"

namespace {

// A dictionary line: kw="<bytes>" with '"' and '\' escaped.
void entry(const std::string& text) {
  std::string escaped;
  for (const char c : "\"" + text + "\"") {
    if (c == '"' || c == '\\') escaped += '\\';
    escaped += c;
  }
  std::printf("\"%s\"\n", escaped.c_str());
}

}  // namespace

int main() {
  std::set<std::string> words = {"schema_version", "name",       "description", "limits",    "max_cases",
                                 "base",           "cases",      "sweep",       "checks",    "grade",
                                 "parameters",     "quantity",   "expected",    "increasing", "decreasing",
                                 "tie_tolerance"};
  for (const auto& p : study::schema()) {
    words.insert(p.section);
    words.insert(p.key);
    words.insert(p.path);
    for (const auto& o : p.options) words.insert(o);
  }
  for (const auto& q : contract::kQuantities) words.insert(std::string(q.key));
  for (const auto& w : words) entry(w);
  return 0;
}
