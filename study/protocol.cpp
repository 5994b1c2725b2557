// The protocol half of the reader: the file (syntax, duplicate keys), the top level, the deep
// merge base <- case <- sweep with the origin of every value, the sweep expansion, the names and
// the ranking checks. The configuration rules are in protocol_config.cpp.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "study/protocol.hpp"
#include "contract/quantities.hpp"
#include "study/protocol_limits.hpp"

namespace study {

using nlohmann::json;

namespace {

std::string render(const std::string& file, const std::string& path, const std::optional<json>& value,
                   const std::string& reason) {
  std::string text = file.empty() ? "" : file + ": ";
  if (!path.empty()) {
    text += path;
    if (value) text += " = " + value->dump();
    text += ": ";
  }
  return text + reason;
}

}  // namespace

ProtocolError::ProtocolError(std::string path, std::optional<json> value, std::string reason, std::string file)
    : std::runtime_error(render(file, path, value, reason)),
      path_(std::move(path)),
      value_(std::move(value)),
      reason_(std::move(reason)),
      file_(std::move(file)) {}

ProtocolError ProtocolError::in_file(const std::string& file) const { return {path_, value_, reason_, file}; }

namespace {

using detail::join;
using detail::suggest;

[[noreturn]] void fail(const std::string& path, const json& value, const std::string& reason) {
  throw ProtocolError(path, value, reason);
}
[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw ProtocolError(path, std::nullopt, reason);
}

std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

void check_keys(const json& object, const std::string& path, const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : object.items())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      fail(join(path, key), "unknown key" + suggest(key, allowed));
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return text;
}

const std::string kNameRule = "must match [A-Za-z0-9][A-Za-z0-9_.-]* (at most 64 characters)";

// Case and protocol names become folder names.
void check_name(const std::string& name, const std::string& path, const std::string& note = {}) {
  bool ok = !name.empty() && name.size() <= 64 && std::isalnum(static_cast<unsigned char>(name[0]));
  for (char ch : name)
    ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' || ch == '-');
  if (!ok) fail(path, name, kNameRule + note);
  if (name.find("..") != std::string::npos) fail(path, name, "must not contain \"..\" (a folder name)" + note);
  const std::string lower = lowercase(name);
  if (lower == "report") fail(path, name, "is reserved (the report folder)" + note);
  if (lower == "superseded") fail(path, name, "is reserved (the folder of superseded results)" + note);
  for (const char* file : {"protocol.json", "summary.json", "summary.csv"})
    if (lower == file) fail(path, name, std::string("is reserved (the study's ") + file + ")" + note);
}

std::string get_string(const json& object, const std::string& key, const std::string& path) {
  const json& v = object.at(key);
  if (!v.is_string()) fail(join(path, key), v, "must be a string");
  return v.get<std::string>();
}

// A case before resolution: the merged configuration and where each value came from.
struct Draft {
  std::string name;
  std::string name_path;  // where the name is (or comes from), for duplicate-name messages
  std::string where;      // the case, for "also ..." in duplicate-name messages
  std::optional<double> grade;
  json merged = json::object();
  detail::Origins origins;
  std::string defaults_path, own_path;
};

void overlay(Draft& draft, const json& sections, const std::string& path) {
  for (const auto& [section, value] : sections.items()) {
    if (!detail::is_section(section)) continue;
    for (const auto& [key, v] : value.items()) {
      draft.merged[section][key] = v;
      draft.origins[section + "." + key] = join(join(path, section), key);
    }
  }
}

void set_parameter(Draft& draft, const std::string& parameter, const json& value, const std::string& path) {
  const auto dot = parameter.find('.');
  draft.merged[parameter.substr(0, dot)][parameter.substr(dot + 1)] = value;
  draft.origins[parameter] = path;
}

std::string value_label(const json& v) {
  std::string text;
  if (v.is_number()) {
    text = detail::format_number(v.get<double>());
  } else if (v.is_string()) {
    text = v.get<std::string>();
  } else {
    text = v.dump();  // true, false, null
  }
  text.erase(std::remove(text.begin(), text.end(), '+'), text.end());
  return text;
}

struct Sweep {
  std::vector<std::string> parameters;       // sorted key order (a JSON object's order)
  std::vector<std::vector<json>> values;     // per parameter
  std::optional<std::size_t> grade;          // index into parameters
  std::optional<std::string> prefix;
};

Sweep read_sweep(const json& sweep) {
  if (!sweep.is_object()) fail("sweep", sweep, "must be an object {\"parameters\": {...}, \"grade\": ..., \"name\": ...}");
  check_keys(sweep, "sweep", {"parameters", "grade", "name"});
  if (!sweep.contains("parameters")) fail("sweep.parameters", "required");
  const json& parameters = sweep.at("parameters");
  if (!parameters.is_object() || parameters.empty())
    fail("sweep.parameters", parameters, "must be a non-empty object {\"section.key\": [values], ...}");
  Sweep s;
  const auto sweepable = detail::parameter_names(true);
  for (const auto& [key, list] : parameters.items()) {
    const std::string path = "sweep.parameters." + key;
    if (std::find(sweepable.begin(), sweepable.end(), key) == sweepable.end()) {
      const auto all = detail::parameter_names(false);
      if (std::find(all.begin(), all.end(), key) != all.end()) fail(path, "cannot be swept (array-valued)");
      fail(path, "no such parameter" + suggest(key, sweepable));
    }
    if (!list.is_array() || list.empty()) fail(path, list, "must be a non-empty array of values");
    std::vector<json> values;
    std::map<std::string, std::size_t> seen;  // a value's identity (numbers by value: 1 = 1.0) -> index
    for (std::size_t i = 0; i < list.size(); ++i) {
      detail::check_parameter(key, list[i], index(path, i));
      const std::string identity =
          list[i].is_number() ? "n" + detail::format_number(list[i].get<double>()) : "j" + list[i].dump();
      const auto [it, fresh] = seen.emplace(identity, i);
      if (!fresh) fail(index(path, i), list[i], "duplicate value (also " + index(path, it->second) + ")");
      values.push_back(list[i]);
    }
    s.parameters.push_back(key);
    s.values.push_back(std::move(values));
  }
  if (sweep.contains("grade")) {
    const std::string g = get_string(sweep, "grade", "sweep");
    const auto it = std::find(s.parameters.begin(), s.parameters.end(), g);
    if (it == s.parameters.end()) fail("sweep.grade", g, "not a swept parameter" + suggest(g, s.parameters));
    s.grade = static_cast<std::size_t>(it - s.parameters.begin());
  }
  if (sweep.contains("name")) s.prefix = get_string(sweep, "name", "sweep");
  return s;
}

// limits.max_cases (top level): the most cases the protocol may generate.
long read_max_cases(const json& protocol) {
  if (!protocol.contains("limits")) return ReaderLimits::default_max_cases;
  const json& limits = protocol.at("limits");
  if (!limits.is_object()) fail("limits", limits, "must be an object {\"max_cases\": ...}");
  check_keys(limits, "limits", {"max_cases"});
  if (!limits.contains("max_cases")) return ReaderLimits::default_max_cases;
  const json& m = limits.at("max_cases");
  const double x = m.is_number() ? m.get<double>() : NAN;
  if (!(x >= 1 && x <= ReaderLimits::max_cases_ceiling && x == std::floor(x)))
    fail("limits.max_cases", m, "must be an integer in [1, " + std::to_string(ReaderLimits::max_cases_ceiling) + "]");
  return static_cast<long>(x);
}

// Refuses `count` cases (computed, not built) beyond limits.max_cases, naming `path`.
void check_case_count(double count, long max_cases, const std::string& path, const std::string& what) {
  if (count <= static_cast<double>(max_cases)) return;
  const std::string cases = count < 1e15 ? std::to_string(static_cast<long long>(count)) : detail::format_number(count);
  std::string reason = what + " " + cases + " cases: at most limits.max_cases = " +
                       std::to_string(max_cases) + " are run";
  if (count <= static_cast<double>(ReaderLimits::max_cases_ceiling))
    reason += "; raise it with {\"limits\": {\"max_cases\": " + cases +
              "}} at the top level of the protocol";
  else
    reason += " (the limit can be raised to " + std::to_string(ReaderLimits::max_cases_ceiling) +
              " at most: split the study)";
  fail(path, reason);
}

// Cartesian product of the sweep on one draft (the first parameter varies slowest).
std::vector<Draft> expand(const Draft& parent, const Sweep& sweep, const std::string& prefix) {
  std::vector<Draft> out;
  std::vector<std::size_t> position(sweep.parameters.size(), 0);
  while (true) {
    Draft d = parent;
    d.name = prefix;
    for (std::size_t p = 0; p < sweep.parameters.size(); ++p) {
      const std::string& key = sweep.parameters[p];
      const json& value = sweep.values[p][position[p]];
      set_parameter(d, key, value, index("sweep.parameters." + key, position[p]));
      d.name.append("_").append(key.substr(key.rfind('.') + 1)).append("_").append(value_label(value));
    }
    if (sweep.grade) d.grade = static_cast<double>(position[*sweep.grade] + 1);
    out.push_back(std::move(d));
    std::size_t p = sweep.parameters.size();
    while (p > 0) {
      --p;
      if (++position[p] < sweep.values[p].size()) break;
      position[p] = 0;
      if (p == 0) return out;
    }
  }
}

void flatten_leaves(const json& j, const std::string& prefix, std::map<std::string, json>& out) {
  if (!j.is_object()) {
    out[prefix] = j;
    return;
  }
  for (const auto& [k, v] : j.items()) flatten_leaves(v, prefix.empty() ? k : prefix + "." + k, out);
}

// The graded cases of a sweep over the grade and other parameters, grouped by everything but the
// grade parameter: each group is one ranking (its label: the values that tell the groups apart).
std::vector<std::pair<std::string, std::vector<std::string>>> grade_slices(const std::vector<CaseSpec>& cases,
                                                                           const std::string& grade_parameter) {
  std::vector<std::string> keys;  // one per group
  std::vector<std::map<std::string, json>> representatives;
  std::vector<std::vector<std::string>> members;
  for (const auto& c : cases) {
    if (!c.grade) continue;
    std::map<std::string, json> leaves;
    flatten_leaves(c.resolved, "", leaves);
    leaves.erase(grade_parameter);
    leaves.erase("output.snapshot_times");
    const std::string key = json(leaves).dump();
    const auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      representatives.push_back(leaves);
      members.push_back({c.name});
    } else {
      members[static_cast<std::size_t>(it - keys.begin())].push_back(c.name);
    }
  }
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  for (std::size_t g = 0; g < keys.size(); ++g) {
    std::string label;
    for (const auto& leaf : representatives[g]) {
      const std::string& path = leaf.first;
      const json& value = leaf.second;
      const bool varies = std::any_of(representatives.begin(), representatives.end(),
                                      [&](const auto& r) { return r.at(path) != value; });
      if (varies) label += (label.empty() ? "" : ", ") + path + " = " + value.dump();
    }
    out.emplace_back(label, members[g]);
  }
  return out;
}

RankingCheck read_check(const json& check, const std::string& path, const std::vector<CaseSpec>& cases) {
  if (!check.is_object()) fail(path, check, "must be an object {\"quantity\": ..., \"expected\": ...}");
  check_keys(check, path, {"quantity", "expected", "cases", "tie_tolerance", "gate"});
  RankingCheck r;
  if (!check.contains("quantity")) fail(join(path, "quantity"), "required");
  r.quantity = get_string(check, "quantity", path);
  if (!contract::find_quantity(r.quantity)) {
    std::vector<std::string> keys;
    for (const auto& q : contract::kQuantities) keys.emplace_back(q.key);
    fail(join(path, "quantity"), r.quantity, "unknown quantity" + suggest(r.quantity, keys));
  }
  if (!check.contains("expected")) fail(join(path, "expected"), "required (\"increasing\" or \"decreasing\")");
  const std::string expected = get_string(check, "expected", path);
  if (expected == "increasing") {
    r.expected = Direction::increasing;
  } else if (expected == "decreasing") {
    r.expected = Direction::decreasing;
  } else {
    fail(join(path, "expected"), expected,
         "must be \"increasing\" or \"decreasing\"" + suggest(expected, {"increasing", "decreasing"}));
  }
  if (check.contains("tie_tolerance")) {
    const json& t = check.at("tie_tolerance");
    if (!t.is_number() || !std::isfinite(t.get<double>())) fail(join(path, "tie_tolerance"), t, "must be a number");
    r.tie_tolerance = t.get<double>();
    if (!(r.tie_tolerance >= 0 && r.tie_tolerance < 1)) fail(join(path, "tie_tolerance"), t, "must lie in [0, 1)");
  }
  if (check.contains("gate")) {
    if (!check.at("gate").is_boolean()) fail(join(path, "gate"), check.at("gate"), "must be true or false");
    r.gate = check.at("gate").get<bool>();
  }
  std::vector<std::string> names;
  for (const auto& c : cases) names.push_back(c.name);
  const auto find_case = [&](const std::string& name) -> const CaseSpec* {
    for (const auto& c : cases)
      if (c.name == name) return &c;
    return nullptr;
  };
  std::vector<std::string> paths;  // where each case of the check is named
  if (check.contains("cases")) {
    const json& list = check.at("cases");
    const std::string lpath = join(path, "cases");
    if (!list.is_array()) fail(lpath, list, "must be an array of case names");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string p = index(lpath, i);
      if (!list[i].is_string()) fail(p, list[i], "must be a case name (a string)");
      const std::string name = list[i].get<std::string>();
      const CaseSpec* c = find_case(name);
      if (!c) fail(p, name, "no such case" + suggest(name, names));
      if (!c->grade) fail(p, name, "the case has no grade (a ranking needs one)");
      for (std::size_t k = 0; k < r.cases.size(); ++k)
        if (r.cases[k] == name) fail(p, name, "listed twice (also " + paths[k] + ")");
      r.cases.push_back(name);
      paths.push_back(p);
    }
    if (r.cases.size() < 2) fail(lpath, list, "a ranking needs at least 2 cases");
  } else {
    for (const auto& c : cases)
      if (c.grade) {
        r.cases.push_back(c.name);
        paths.push_back({});
      }
    if (r.cases.size() < 2)
      fail(path, "a ranking needs at least 2 cases with a grade (the protocol has " + std::to_string(r.cases.size()) +
                     "); give grades or list the cases");
  }
  for (std::size_t i = 0; i < r.cases.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (*find_case(r.cases[i])->grade == *find_case(r.cases[k])->grade) {
        const std::string why = "has the same grade (" + detail::format_number(*find_case(r.cases[i])->grade) +
                                ") as case \"" + r.cases[k] + "\": a ranking needs distinct grades";
        if (paths[i].empty()) fail(path, "case \"" + r.cases[i] + "\" " + why);
        fail(paths[i], r.cases[i], why);
      }
  return r;
}

// Duplicate object keys (nlohmann keeps the last one silently) -> ProtocolError with the path.
class DuplicateKeyGuard {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        frames_.push_back({false, 0, {}, {}});
        break;
      case json::parse_event_t::array_start:
        frames_.push_back({true, 0, {}, {}});
        break;
      case json::parse_event_t::key: {
        auto& top = frames_.back();
        const std::string key = parsed.get<std::string>();
        if (!top.keys.insert(key).second) {
          std::string path;
          for (std::size_t i = 0; i + 1 < frames_.size(); ++i)
            path = frames_[i].is_array ? index(path, frames_[i].index) : join(path, frames_[i].key);
          throw ProtocolError(join(path, key), std::nullopt,
                              "duplicate key (JSON parsers keep only one of them; remove the other)");
        }
        top.key = key;
        break;
      }
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
        break;
      case json::parse_event_t::value:
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool is_array;
    std::size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> frames_;
};

}  // namespace

Protocol parse_protocol(const json& protocol, const std::string& default_name) {
  if (!protocol.is_object())
    throw ProtocolError("", std::nullopt, std::string("a protocol must be a JSON object (found ") + protocol.type_name() + ")");
  check_keys(protocol, "", {"schema_version", "name", "description", "limits", "base", "cases", "sweep", "checks"});
  const long max_cases = read_max_cases(protocol);
  Protocol p;
  p.source = protocol;

  if (protocol.contains("schema_version")) {
    const json& v = protocol.at("schema_version");
    if (!v.is_number() || v.get<double>() != 1) fail("schema_version", v, "unsupported (this reader knows version 1)");
  }
  if (protocol.contains("name")) {
    p.name = get_string(protocol, "name", "");
    check_name(p.name, "name");
  } else {
    p.name = default_name;
    check_name(p.name, "name", " (the file name; set \"name\")");
  }
  if (protocol.contains("description")) p.description = get_string(protocol, "description", "");

  // base
  json base = json::object();
  if (protocol.contains("base")) {
    base = protocol.at("base");
    if (!base.is_object()) fail("base", base, "must be an object (a partial configuration)");
    for (const auto& [section, value] : base.items()) detail::check_section(section, value, join("base", section));
  }
  Draft base_draft;
  overlay(base_draft, base, "base");

  // explicit cases
  std::vector<Draft> drafts;
  const bool has_cases = protocol.contains("cases");
  if (has_cases) {
    const json& cases = protocol.at("cases");
    if (!cases.is_array()) fail("cases", cases, "must be an array of case objects");
    if (cases.empty()) fail("cases", cases, "must contain at least one case (omit \"cases\" to run the base)");
    check_case_count(static_cast<double>(cases.size()), max_cases, "cases", "lists");
    std::vector<std::string> allowed = {"name", "grade"};
    for (const auto& s : detail::section_names()) allowed.push_back(s);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::string path = index("cases", i);
      const json& c = cases[i];
      if (!c.is_object()) fail(path, c, "must be an object {\"name\": ..., sections...}");
      for (const auto& [key, value] : c.items()) {
        if (key == "name" || key == "grade") continue;
        if (!detail::is_section(key)) fail(join(path, key), "unknown key" + suggest(key, allowed));
        detail::check_section(key, value, join(path, key));
      }
      if (!c.contains("name")) fail(join(path, "name"), "required");
      Draft d = base_draft;
      d.name = get_string(c, "name", path);
      d.name_path = join(path, "name");
      d.where = path;
      check_name(d.name, d.name_path);
      if (c.contains("grade")) {
        const json& g = c.at("grade");
        if (!g.is_number()) fail(join(path, "grade"), g, "must be a number");
        if (!std::isfinite(g.get<double>())) fail(join(path, "grade"), g, "must be a finite number");
        d.grade = g.get<double>();
      }
      overlay(d, c, path);
      d.defaults_path = d.own_path = path;
      drafts.push_back(std::move(d));
    }
  }

  // sweep
  std::optional<std::string> grade_parameter;
  if (protocol.contains("sweep")) {
    const Sweep sweep = read_sweep(protocol.at("sweep"));
    if (sweep.grade) grade_parameter = sweep.parameters[*sweep.grade];
    // The number of cases, as a product, before any is built.
    double count = has_cases ? static_cast<double>(drafts.size()) : 1.0;
    for (const auto& values : sweep.values) count *= static_cast<double>(values.size());
    check_case_count(count, max_cases, "sweep.parameters", has_cases ? "with the cases, the sweep generates" : "generates");
    std::vector<Draft> expanded;
    if (has_cases) {
      if (sweep.prefix) fail("sweep.name", *sweep.prefix, "only for a sweep of the base (with \"cases\", each case's name is the prefix)");
      for (std::size_t i = 0; i < drafts.size(); ++i) {
        if (sweep.grade && drafts[i].grade)
          fail(index("cases", i) + ".grade", *drafts[i].grade, "conflicts with sweep.grade (the sweep sets the grades)");
        for (auto& d : expand(drafts[i], sweep, drafts[i].name)) {
          d.where = "the sweep of " + index("cases", i);
          expanded.push_back(std::move(d));
        }
      }
    } else {
      base_draft.name_path = sweep.prefix ? "sweep.name" : "name";
      base_draft.defaults_path = "base";
      base_draft.own_path = "";
      base_draft.where = "the sweep of the base";
      expanded = expand(base_draft, sweep, sweep.prefix ? *sweep.prefix : p.name);
    }
    for (auto& d : expanded) {
      check_name(d.name, "sweep", " (a generated case name)");
    }
    drafts = std::move(expanded);
  } else if (!has_cases) {
    base_draft.name = p.name;
    base_draft.name_path = "name";
    base_draft.defaults_path = base_draft.own_path = "base";
    drafts.push_back(std::move(base_draft));
  }

  // unique names, also up to letter case (they are folder names: case-insensitive file systems)
  std::unordered_map<std::string, std::size_t> by_name;
  for (std::size_t i = 0; i < drafts.size(); ++i) {
    const auto [it, fresh] = by_name.emplace(lowercase(drafts[i].name), i);
    if (fresh) continue;
    const Draft& other = drafts[it->second];
    if (other.name == drafts[i].name)
      fail(drafts[i].name_path, drafts[i].name, "duplicate case name (also " + other.where + ")");
    fail(drafts[i].name_path, drafts[i].name,
         "equals the case name \"" + other.name + "\" up to letter case (also " + other.where +
             "): case names are folder names, which collide on case-insensitive file systems");
  }

  // resolve (one case at a time: the first invalid case stops the study)
  const bool several = drafts.size() > 1;
  for (const auto& d : drafts) {
    CaseSpec c;
    c.name = d.name;
    c.grade = d.grade;
    c.config = detail::resolve_config(d.merged, d.origins, d.defaults_path, d.own_path, several ? d.name : "");
    c.resolved = to_json(c.config);
    const double ratio = c.config.uncertainty.mesh_ratio;
    const int levels = c.config.uncertainty.levels;
    const double fine_h = c.config.mesh.h;
    p.cases.push_back(std::move(c));
    if (!(ratio > 1)) continue;
    // Its companions: the same case on the coarser meshes, validated like any case.
    for (int level = 1; level < levels; ++level) {
      static constexpr const char* kSuffix[] = {"", "-coarse", "-coarser"};
      Draft e = d;
      e.name = d.name + kSuffix[level];
      e.merged["mesh"]["h"] = fine_h * std::pow(ratio, level);
      e.merged["uncertainty"]["mesh_ratio"] = 1.0;
      e.merged["uncertainty"]["levels"] = 2;
      e.merged["reference"]["body_fitted"] = false;  // the reference is the fine case's
      // A coarse mesh.h out of range is reported at the key that made it.
      // (uncertainty.mesh_ratio for the first companion, uncertainty.levels for the second).
      const std::string cause = level == 1 ? "uncertainty.mesh_ratio" : "uncertainty.levels";
      const auto cause_origin = e.origins.find(cause);
      const std::string origin = cause_origin == e.origins.end() ? cause : cause_origin->second;
      e.origins["mesh.h"] = e.origins["uncertainty.mesh_ratio"] = e.origins["uncertainty.levels"] = origin;
      check_name(e.name, e.name_path,
                 std::string(" (the name of a companion run: the case name + \"") + kSuffix[level] + "\")");
      // Folder names: compared up to letter case, as the cases' own names are.
      for (const auto& other : drafts)
        if (lowercase(other.name) == lowercase(e.name))
          fail(other.name_path, other.name, "collides with the companion run \"" + e.name + "\" of case \"" + d.name + "\"");
      CaseSpec k;
      k.name = e.name;
      try {
        // No case name for the resolver's own tag: the messages below name the companion run.
        k.config = detail::resolve_config(e.merged, e.origins, e.defaults_path, e.own_path, "");
      } catch (const ProtocolError& error) {
        const double coarse_h = e.merged["mesh"]["h"].get<double>();
        const std::string mesh = detail::format_number(fine_h) + " x mesh_ratio " + detail::format_number(ratio) +
                                 (level == 1 ? "" : "^2");
        // At the cause's path only mesh.h can fail (the companion's own mesh_ratio 1 and levels 2
        // are valid): name the key, its value and the mesh it asked for.
        if (error.path() == origin)
          throw ProtocolError(origin, level == 1 ? json(ratio) : json(levels),
                              "makes the companion run \"" + e.name + "\" use mesh.h = " + detail::format_number(coarse_h) +
                                  " (" + mesh + "), where mesh.h " + error.reason());
        // Elsewhere a rule that the case's own mesh met fails on the coarser one: say so.
        throw ProtocolError(error.path(), error.value(),
                            error.reason() + " (in the companion run \"" + e.name + "\", on mesh.h = " +
                                detail::format_number(coarse_h) + " = " + mesh + ": refine the case's mesh or lower " +
                                (level == 1 ? "uncertainty.mesh_ratio" : "uncertainty.mesh_ratio or uncertainty.levels") +
                                ")");
      }
      k.resolved = to_json(k.config);
      k.companion_of = d.name;
      k.companion_level = level;
      p.cases.push_back(std::move(k));
    }
  }

  if (protocol.contains("checks")) {
    const json& checks = protocol.at("checks");
    if (!checks.is_array()) fail("checks", checks, "must be an array of ranking checks");
    for (std::size_t i = 0; i < checks.size(); ++i) {
      // A check without "cases" over a sweep of the grade and other parameters ranks the grades
      // within each slice of the other parameters.
      const bool sliced = grade_parameter && checks[i].is_object() && !checks[i].contains("cases") &&
                          grade_slices(p.cases, *grade_parameter).size() > 1;
      if (!sliced) {
        p.checks.push_back(read_check(checks[i], index("checks", i), p.cases));
        continue;
      }
      for (const auto& [label, names] : grade_slices(p.cases, *grade_parameter)) {
        json one = checks[i];
        one["cases"] = names;
        RankingCheck r = read_check(one, index("checks", i), p.cases);
        r.slice = label;
        p.checks.push_back(std::move(r));
      }
    }
  }
  return p;
}

Protocol read_protocol(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw ProtocolError("", std::nullopt, "cannot read the protocol: no such file", name);
  if (!std::filesystem::is_regular_file(file, ec))
    throw ProtocolError("", std::nullopt, "cannot read the protocol: not a regular file", name);
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) {
    throw ProtocolError("", std::nullopt, std::string("cannot read the protocol: ") + std::strerror(errno), name);
  }
  try {
    return parse_protocol_text(text.str(), file.stem().string());
  } catch (const ProtocolError& e) {
    throw e.in_file(name);
  }
}

Protocol parse_protocol_text(const std::string& content, const std::string& default_name) {
  check_text_limits(content);
  json j;
  try {
    j = json::parse(content, DuplicateKeyGuard{});
  } catch (const json::parse_error& e) {
    // Line and column of the byte where parsing stopped (e.byte is 1-based).
    const std::size_t stop = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, content.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < stop; ++i) {
      if (content[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string message = e.what();
    const auto at = message.find("column ");
    if (at != std::string::npos) {
      const auto colon = message.find(": ", at);
      if (colon != std::string::npos) message = message.substr(colon + 2);
    }
    throw ProtocolError("", std::nullopt,
                        "invalid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
                            message);
  } catch (const json::out_of_range& e) {
    // A number beyond double (1e400): nlohmann names the token, not its position.
    std::string message = e.what();
    if (const auto bracket = message.find("] "); bracket != std::string::npos) message = message.substr(bracket + 2);
    std::string where;
    const auto q1 = message.find('\''), q2 = message.rfind('\'');
    if (q1 != std::string::npos && q2 > q1) {
      const auto at = content.find(message.substr(q1 + 1, q2 - q1 - 1));
      if (at != std::string::npos) {
        const auto line_start = content.rfind('\n', at);
        const std::size_t line = 1 + std::count(content.begin(), content.begin() + static_cast<long>(at), '\n');
        const std::size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
        where = " at line " + std::to_string(line) + ", column " + std::to_string(column);
      }
    }
    throw ProtocolError("", std::nullopt, "invalid JSON" + where + ": " + message);
  }
  return parse_protocol(j, default_name);
}

}  // namespace study
