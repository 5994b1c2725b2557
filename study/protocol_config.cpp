// The case configuration half of the protocol reader, driven by the schema table
// (study/schema.cpp): the type of every given value, the resolution of a merged configuration
// into a CaseConfig (defaults, given values, static ranges, the rules between keys of
// config_rules.cpp, and every check the engine would make), and to_json.
#include <algorithm>
#include <charconv>
#include <cmath>

#include "engine/common/errors.hpp"
#include "study/config_rules.hpp"
#include "study/protocol.hpp"
#include "study/resolver.hpp"
#include "study/schema.hpp"
#include "study/to_engine.hpp"

namespace study {
namespace detail {

using nlohmann::json;

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = up;
    }
  }
  return row[b.size()];
}

[[noreturn]] void fail_type(const std::string& path, const json& value, const std::string& reason) {
  throw ProtocolError(path, value, reason);
}

void check_number(const json& v, const std::string& path) {
  if (!v.is_number()) fail_type(path, v, "must be a number");
  if (!std::isfinite(v.get<double>())) fail_type(path, v, "must be a finite number");
}

// The JSON type of one value of `p` (ranges come later, in the resolved case).
void check_value(const Parameter& p, const json& v, const std::string& path) {
  switch (p.type) {
    case ValueType::number:
      check_number(v, path);
      return;
    case ValueType::integer: {
      if (!v.is_number()) fail_type(path, v, "must be an integer");
      const double x = v.get<double>();
      if (!std::isfinite(x) || x != std::floor(x)) fail_type(path, v, "must be an integer");
      if (std::abs(x) > p.max_integer) fail_type(path, v, "must be an integer of at most " + format_number(p.max_integer));
      return;
    }
    case ValueType::boolean:
      if (!v.is_boolean()) fail_type(path, v, "must be true or false");
      return;
    case ValueType::choice: {
      std::string list;
      for (const auto& o : p.options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
      if (!v.is_string()) fail_type(path, v, "must be one of " + list);
      const auto s = v.get<std::string>();
      if (std::find(p.options.begin(), p.options.end(), s) == p.options.end())
        fail_type(path, v, "must be one of " + list + suggest(s, p.options));
      return;
    }
    case ValueType::number_or_null:
      if (v.is_null()) return;
      if (!v.is_number()) fail_type(path, v, "must be a number or null");
      check_number(v, path);
      return;
    case ValueType::number_array:
      if (!v.is_array()) fail_type(path, v, "must be an array of numbers");
      for (std::size_t i = 0; i < v.size(); ++i) check_number(v[i], path + "[" + std::to_string(i) + "]");
      return;
  }
}

// The static range of `p` on its value in the resolved case (each element of an array).
void check_range(const Resolver& r, const Parameter& p, const CaseConfig& c) {
  if (p.range.text.empty()) return;
  const json value = p.get(c);
  if (p.type == ValueType::number_array) {
    for (std::size_t i = 0; i < value.size(); ++i)
      if (!p.range.contains(value[i].get<double>())) r.fail(p.section, p.key, value, p.range.requirement(), i);
    return;
  }
  if (value.is_null()) return;
  if (!p.range.contains(value.get<double>())) r.fail(p.section, p.key, value, p.range.requirement());
}

// What the engine would refuse, refused here: the case mapped onto the engine's input and
// validated by the engine's own checks, its errors named by protocol path.
void check_engine_accepts(const Resolver& r, const CaseConfig& c) {
  try {
    engine::validate(to_case_input(c, {}));
  } catch (const engine::InvalidInput& e) {
    const std::string path = protocol_path(e.parameter());
    if (path.empty()) throw ProtocolError("", std::nullopt, std::string("the engine refuses this case: ") + e.what());
    const Parameter* p = find_parameter(path);
    r.fail_at(path, p ? p->get(c) : json(e.value()), e.reason());
  }
}

}  // namespace

// ---- the resolver --------------------------------------------------------------------------------

Resolver::Resolver(const json& merged, const Origins& origins, std::string defaults_path, std::string own_path,
                   std::string case_name)
    : merged_(merged),
      origins_(origins),
      defaults_path_(std::move(defaults_path)),
      own_path_(std::move(own_path)),
      case_name_(std::move(case_name)) {}

const json* Resolver::find(const std::string& section, const std::string& key) const {
  const auto s = merged_.find(section);
  if (s == merged_.end() || !s->is_object()) return nullptr;
  const auto k = s->find(key);
  return k == s->end() ? nullptr : &*k;
}

std::string Resolver::path(const std::string& section, const std::string& key) const {
  const auto o = origins_.find(section + "." + key);
  if (o != origins_.end()) return o->second;
  return join(join(defaults_path_, section), key);
}

void Resolver::fail(const std::string& section, const std::string& key, const json& current,
                    const std::string& reason, std::optional<std::size_t> element) const {
  const json* v = find(section, key);
  std::string why = reason;
  if (!v) why += " (default value)";
  const std::string p = path(section, key);
  const bool elsewhere = own_path_.empty() || (p != own_path_ && p.rfind(own_path_ + ".", 0) != 0);
  if (!case_name_.empty() && elsewhere) why += " (case \"" + case_name_ + "\")";
  if (element) throw ProtocolError(p + "[" + std::to_string(*element) + "]", (v ? *v : current)[*element], why);
  throw ProtocolError(p, v ? *v : current, why);
}

void Resolver::missing(const std::string& section, const std::string& key, const std::string& reason) const {
  std::string why = reason;
  if (!case_name_.empty() && own_path_.empty()) why += " (case \"" + case_name_ + "\")";
  throw ProtocolError(path(section, key), std::nullopt, why);
}

void Resolver::fail_at(const std::string& parameter, const json& current, const std::string& reason) const {
  const auto dot = parameter.find('.');
  fail(parameter.substr(0, dot), parameter.substr(dot + 1), current, reason);
}

// ---- shared helpers ----------------------------------------------------------------------------

std::string format_number(double value) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, r.ptr);
}

std::string join(const std::string& prefix, const std::string& key) {
  if (key.empty()) return prefix + "[\"\"]";
  return prefix.empty() ? key : prefix + "." + key;
}

std::string suggest(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (!best || d < best_distance) {
      best = &c;
      best_distance = d;
    }
  }
  const std::size_t allowed = std::max<std::size_t>(2, word.size() / 3);
  if (best && best_distance > 0 && best_distance <= allowed) return " (did you mean \"" + *best + "\"?)";
  // a part of the key ("tolerance" for "tie_tolerance")
  if (word.size() >= 4)
    for (const auto& c : candidates)
      if (c.find(word) != std::string::npos) return " (did you mean \"" + c + "\"?)";
  return {};
}

const std::vector<std::string>& section_names() { return study::section_names(); }

bool is_section(std::string_view name) {
  const auto& names = section_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::string> parameter_names(bool sweepable) {
  std::vector<std::string> names;
  for (const auto& p : schema())
    if (!sweepable || p.sweepable()) names.push_back(p.path);
  return names;
}

void check_section(const std::string& section, const json& value, const std::string& path) {
  if (!is_section(section)) throw ProtocolError(path, std::nullopt, "unknown key" + suggest(section, section_names()));
  if (!value.is_object()) throw ProtocolError(path, value, "must be an object (a configuration section)");
  for (const auto& [key, v] : value.items()) {
    const Parameter* p = find_parameter(section + "." + key);
    if (!p && section == "limits" && key == "max_cases")
      throw ProtocolError(join(path, key), std::nullopt,
                          "unknown key: limits.max_cases is protocol-wide, set it at the top level "
                          "({\"limits\": {\"max_cases\": N}} beside \"base\")");
    if (!p) throw ProtocolError(join(path, key), std::nullopt, "unknown key" + suggest(key, keys_of(section)));
    check_value(*p, v, join(path, key));
  }
}

void check_parameter(const std::string& parameter, const json& value, const std::string& path) {
  const Parameter* p = find_parameter(parameter);
  if (!p) throw ProtocolError(path, std::nullopt, "no such parameter" + suggest(parameter, parameter_names(false)));
  check_value(*p, value, path);
}

CaseConfig resolve_config(const json& merged, const Origins& origins, const std::string& defaults_path,
                          const std::string& own_path, const std::string& case_name) {
  const Resolver r(merged, origins, defaults_path, own_path, case_name);
  CaseConfig c = default_config();
  for (const auto& p : schema())
    if (const json* v = r.find(p.section, p.key)) p.set(c, *v);
  for (const auto& p : schema())
    if (p.derived.empty() || r.given(p.section, p.key)) check_range(r, p, c);
  apply_rules(r, c);
  check_engine_accepts(r, c);
  return c;
}

}  // namespace detail

nlohmann::json to_json(const CaseConfig& config) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& p : schema()) j[p.section][p.key] = p.get(config);
  return j;
}

CaseConfig config_from_json(const nlohmann::json& config, const std::string& path) {
  if (!config.is_object()) throw ProtocolError(path, config, "must be an object (a case configuration)");
  detail::Origins origins;
  for (const auto& [section, value] : config.items()) {
    detail::check_section(section, value, detail::join(path, section));
    for (const auto& [key, v] : value.items())
      origins[section + "." + key] = detail::join(detail::join(path, section), key);
  }
  return detail::resolve_config(config, origins, path, path, "");
}

}  // namespace study
