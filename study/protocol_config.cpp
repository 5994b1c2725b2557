// The case configuration half of the protocol reader: the key schema (types), to_json, and the
// resolution of a merged configuration into a validated CaseConfig (defaults, derived values,
// ranges). docs/protocols.md is the user-facing description of every rule here.
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <numbers>

#include "study/protocol.hpp"

namespace study {
namespace detail {
namespace {

using nlohmann::json;

enum class Kind { number, integer, boolean, enumeration, number_or_null, number_array };

struct KeySpec {
  std::string name;
  Kind kind;
  std::vector<std::string> options = {};  // enumeration values
  long long max_integer = INT_MAX;        // integer kinds
};

struct SectionSpec {
  std::string name;
  std::vector<KeySpec> keys;
};

const std::vector<SectionSpec>& schema() {
  static const std::vector<SectionSpec> sections = {
      {"geometry",
       {{"length", Kind::number},
        {"height", Kind::number},
        {"sinus", Kind::boolean},
        {"sinus_start", Kind::number},
        {"sinus_length", Kind::number},
        {"sinus_amplitude", Kind::number}}},
      {"mesh",
       {{"h", Kind::number},
        {"refine_begin", Kind::number},
        {"refine_end", Kind::number},
        {"refinement", Kind::number}}},
      {"fluid",
       {{"rho", Kind::number},
        {"eta", Kind::number},
        {"convection", Kind::boolean},
        {"supg", Kind::boolean},
        {"pressure_stabilisation", Kind::number},
        {"refactorisation_interval", Kind::integer}}},
      {"inlet",
       {{"kind", Kind::enumeration, {"paper_pulse", "constant"}},
        {"p0", Kind::number},
        {"t1", Kind::number},
        {"t2", Kind::number},
        {"t3", Kind::number},
        {"t4", Kind::number},
        {"pressure", Kind::number},
        {"outlet_pressure", Kind::number}}},
      {"valve",
       {{"mode", Kind::enumeration, {"none", "free", "fixed", "prescribed"}},
        {"hinge_x", Kind::number},
        {"hinge_y", Kind::number},
        {"length", Kind::number},
        {"inertia", Kind::number},
        {"block_deg", Kind::number},
        {"max_deg", Kind::number},
        {"theta0_deg", Kind::number},
        {"fixed_deg", Kind::number},
        {"prescribed_times", Kind::number_array},
        {"prescribed_deg", Kind::number_array}}},
      {"coupling",
       {{"scheme", Kind::enumeration, {"implicit", "geometry_explicit"}},
        {"acceleration", Kind::enumeration, {"aitken", "constant"}},
        {"relaxation", Kind::number},
        {"tolerance", Kind::number},
        {"absolute_tolerance", Kind::number},
        {"max_iterations", Kind::integer}}},
      {"time",
       {{"mode", Kind::enumeration, {"transient", "steady"}},
        {"dt", Kind::number},
        {"cycles", Kind::integer},
        {"t_end", Kind::number}}},
      {"sections",
       {{"ventricle_x", Kind::number},
        {"aorta_x", Kind::number},
        {"doppler_x", Kind::number_or_null},
        {"spacing", Kind::number},
        {"samples", Kind::integer}}},
      {"output",
       {{"snapshot_times", Kind::number_array},
        {"checkpoint_every", Kind::integer, {}, LONG_MAX}}},
      {"limits", {{"wall_time_s", Kind::number}}},
  };
  return sections;
}

const SectionSpec* find_section(std::string_view name) {
  for (const auto& s : schema())
    if (s.name == name) return &s;
  return nullptr;
}

const KeySpec* find_key(const SectionSpec& section, std::string_view name) {
  for (const auto& k : section.keys)
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> key_names(const SectionSpec& section) {
  std::vector<std::string> names;
  for (const auto& k : section.keys) names.push_back(k.name);
  return names;
}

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

bool finite_number(const json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

[[noreturn]] void fail_type(const std::string& path, const json& value, const std::string& reason) {
  throw ProtocolError(path, value, reason);
}

void check_number(const json& v, const std::string& path) {
  if (!v.is_number()) fail_type(path, v, "must be a number");
  if (!finite_number(v)) fail_type(path, v, "must be a finite number");
}

void check_value(const KeySpec& key, const json& v, const std::string& path) {
  switch (key.kind) {
    case Kind::number:
      check_number(v, path);
      return;
    case Kind::integer: {
      if (!v.is_number()) fail_type(path, v, "must be an integer");
      const double x = v.get<double>();
      if (!std::isfinite(x) || x != std::floor(x)) fail_type(path, v, "must be an integer");
      if (x > static_cast<double>(key.max_integer) || x < -static_cast<double>(key.max_integer))
        fail_type(path, v, "must be an integer of at most " + std::to_string(key.max_integer));
      return;
    }
    case Kind::boolean:
      if (!v.is_boolean()) fail_type(path, v, "must be true or false");
      return;
    case Kind::enumeration: {
      std::string list;
      for (const auto& o : key.options) list += (list.empty() ? "\"" : ", \"") + o + "\"";
      if (!v.is_string()) fail_type(path, v, "must be one of " + list);
      const auto s = v.get<std::string>();
      if (std::find(key.options.begin(), key.options.end(), s) == key.options.end())
        fail_type(path, v, "must be one of " + list + suggest(s, key.options));
      return;
    }
    case Kind::number_or_null:
      if (v.is_null()) return;
      if (!v.is_number()) fail_type(path, v, "must be a number or null");
      check_number(v, path);
      return;
    case Kind::number_array:
      if (!v.is_array()) fail_type(path, v, "must be an array of numbers");
      for (std::size_t i = 0; i < v.size(); ++i) check_number(v[i], path + "[" + std::to_string(i) + "]");
      return;
  }
}

// ---- resolution --------------------------------------------------------------------------------

std::string num(double v) { return format_number(v); }

class Resolver {
 public:
  Resolver(const json& merged, const Origins& origins, std::string defaults_path, std::string own_path,
           std::string case_name)
      : merged_(merged),
        origins_(origins),
        defaults_path_(std::move(defaults_path)),
        own_path_(std::move(own_path)),
        case_name_(std::move(case_name)) {}

  const json* find(const std::string& section, const std::string& key) const {
    const auto s = merged_.find(section);
    if (s == merged_.end() || !s->is_object()) return nullptr;
    const auto k = s->find(key);
    return k == s->end() ? nullptr : &*k;
  }
  bool given(const std::string& section, const std::string& key) const { return find(section, key) != nullptr; }

  std::string path(const std::string& section, const std::string& key) const {
    const auto o = origins_.find(section + "." + key);
    if (o != origins_.end()) return o->second;
    return join(join(defaults_path_, section), key);
  }

  // An error about section.key; `current` is the value in use (reported when the key is absent).
  [[noreturn]] void fail(const std::string& section, const std::string& key, const json& current,
                         const std::string& reason, const std::string& element = {}) const {
    const json* v = find(section, key);
    std::string why = reason;
    if (!v) why += " (default value)";
    const std::string p = path(section, key);
    const bool elsewhere = own_path_.empty() || (p != own_path_ && p.rfind(own_path_ + ".", 0) != 0);
    if (!case_name_.empty() && elsewhere) why += " (case \"" + case_name_ + "\")";
    if (!element.empty()) {
      const json& e = v ? (*v)[std::stoul(element)] : current[std::stoul(element)];
      throw ProtocolError(p + "[" + element + "]", e, why);
    }
    throw ProtocolError(p, v ? *v : current, why);
  }
  // An error about a required key that is absent.
  [[noreturn]] void missing(const std::string& section, const std::string& key, const std::string& reason) const {
    std::string why = reason;
    if (!case_name_.empty() && own_path_.empty()) why += " (case \"" + case_name_ + "\")";
    throw ProtocolError(path(section, key), std::nullopt, why);
  }

  double number(const std::string& section, const std::string& key, double fallback) const {
    const json* v = find(section, key);
    return v ? v->get<double>() : fallback;
  }
  long long integer(const std::string& section, const std::string& key, long long fallback) const {
    const json* v = find(section, key);
    return v ? static_cast<long long>(v->get<double>()) : fallback;
  }
  bool boolean(const std::string& section, const std::string& key, bool fallback) const {
    const json* v = find(section, key);
    return v ? v->get<bool>() : fallback;
  }
  std::string text(const std::string& section, const std::string& key, const std::string& fallback) const {
    const json* v = find(section, key);
    return v ? v->get<std::string>() : fallback;
  }
  std::vector<double> numbers(const std::string& section, const std::string& key,
                              const std::vector<double>& fallback) const {
    const json* v = find(section, key);
    return v ? v->get<std::vector<double>>() : fallback;
  }

  // Range helpers: open/closed interval tests with messages "must lie in (a, b]" etc.
  void in_range(const std::string& section, const std::string& key, double x, double lo, bool lo_open, double hi,
                bool hi_open, const std::string& note = {}) const {
    const bool ok = (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok)
      fail(section, key, x,
           std::string("must lie in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]") +
               (note.empty() ? "" : " (" + note + ")"));
  }
  void positive(const std::string& section, const std::string& key, double x) const {
    if (!(x > 0)) fail(section, key, x, "must be positive");
  }
  void at_least(const std::string& section, const std::string& key, double x, double lo) const {
    if (!(x >= lo)) fail(section, key, x, "must be at least " + num(lo));
  }

 private:
  const json& merged_;
  const Origins& origins_;
  std::string defaults_path_, own_path_, case_name_;
};

template <class E>
E parse_enum(const std::string& s, std::initializer_list<std::pair<const char*, E>> table) {
  for (const auto& [name, value] : table)
    if (s == name) return value;
  return table.begin()->second;  // unreachable: the type check accepted s
}

const char* name_of(InletKind k) { return k == InletKind::paper_pulse ? "paper_pulse" : "constant"; }
const char* name_of(ValveMode m) {
  switch (m) {
    case ValveMode::none: return "none";
    case ValveMode::free: return "free";
    case ValveMode::fixed: return "fixed";
    case ValveMode::prescribed: return "prescribed";
  }
  return "free";
}
const char* name_of(CouplingSchemeKind k) { return k == CouplingSchemeKind::implicit ? "implicit" : "geometry_explicit"; }
const char* name_of(AccelerationKind k) { return k == AccelerationKind::aitken ? "aitken" : "constant"; }
const char* name_of(TimeMode m) { return m == TimeMode::transient ? "transient" : "steady"; }

// The wall ordinate at x (SPEC §5 sinus: height (1 + a sin^2(pi (x - x_s) / l_s)) on [x_s, x_s + l_s]).
double wall_height(const GeometryConfig& g, double x) {
  if (!g.sinus || x < g.sinus_start || x > g.sinus_start + g.sinus_length) return g.height;
  const double s = std::sin(std::numbers::pi * (x - g.sinus_start) / g.sinus_length);
  return g.height * (1.0 + g.sinus_amplitude * s * s);
}

}  // namespace

// ---- shared helpers ----------------------------------------------------------------------------

std::string format_number(double value) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, r.ptr);
}

std::string join(const std::string& prefix, const std::string& key) {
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

const std::vector<std::string>& section_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& s : schema()) n.push_back(s.name);
    return n;
  }();
  return names;
}

bool is_section(std::string_view name) { return find_section(name) != nullptr; }

std::vector<std::string> parameter_names(bool sweepable) {
  std::vector<std::string> names;
  for (const auto& s : schema())
    for (const auto& k : s.keys)
      if (!sweepable || k.kind != Kind::number_array) names.push_back(s.name + "." + k.name);
  return names;
}

void check_section(const std::string& section, const json& value, const std::string& path) {
  const SectionSpec* spec = find_section(section);
  if (!spec) throw ProtocolError(path, std::nullopt, "unknown key" + suggest(section, section_names()));
  if (!value.is_object()) throw ProtocolError(path, value, "must be an object (a configuration section)");
  for (const auto& [key, v] : value.items()) {
    const KeySpec* k = find_key(*spec, key);
    if (!k) throw ProtocolError(join(path, key), std::nullopt, "unknown key" + suggest(key, key_names(*spec)));
    check_value(*k, v, join(path, key));
  }
}

void check_parameter(const std::string& parameter, const json& value, const std::string& path) {
  const auto dot = parameter.find('.');
  const SectionSpec* s = find_section(parameter.substr(0, dot));
  const KeySpec* k = (s && dot != std::string::npos) ? find_key(*s, parameter.substr(dot + 1)) : nullptr;
  if (!k) throw ProtocolError(path, std::nullopt, "no such parameter" + suggest(parameter, parameter_names(false)));
  check_value(*k, value, path);
}

nlohmann::json to_json_impl(const CaseConfig& c);

CaseConfig resolve_config(const json& merged, const Origins& origins, const std::string& defaults_path,
                          const std::string& own_path, const std::string& case_name) {
  const Resolver r(merged, origins, defaults_path, own_path, case_name);
  CaseConfig c;

  // geometry
  auto& g = c.geometry;
  g.length = r.number("geometry", "length", g.length);
  g.height = r.number("geometry", "height", g.height);
  g.sinus = r.boolean("geometry", "sinus", g.sinus);
  g.sinus_start = r.number("geometry", "sinus_start", g.sinus_start);
  g.sinus_length = r.number("geometry", "sinus_length", g.sinus_length);
  g.sinus_amplitude = r.number("geometry", "sinus_amplitude", g.sinus_amplitude);
  r.positive("geometry", "length", g.length);
  r.positive("geometry", "height", g.height);
  if (g.sinus) {
    r.in_range("geometry", "sinus_amplitude", g.sinus_amplitude, 0, false, 1, true);
    r.in_range("geometry", "sinus_start", g.sinus_start, 0, true, g.length, true, "inside the channel");
    r.in_range("geometry", "sinus_length", g.sinus_length, 0, true, g.length - g.sinus_start, false,
               "the sinus must end inside the channel: sinus_start + sinus_length <= geometry.length");
  }

  // mesh
  auto& m = c.mesh;
  m.h = r.number("mesh", "h", m.h);
  m.refine_begin = r.number("mesh", "refine_begin", m.refine_begin);
  m.refine_end = r.number("mesh", "refine_end", m.refine_end);
  m.refinement = r.number("mesh", "refinement", m.refinement);
  r.in_range("mesh", "h", m.h, 0, true, 0.25, false);
  r.at_least("mesh", "refinement", m.refinement, 1);
  if (m.refinement > 1) {
    r.in_range("mesh", "refine_begin", m.refine_begin, 0, false, g.length, true, "inside the channel");
    r.in_range("mesh", "refine_end", m.refine_end, m.refine_begin, true, g.length, false,
               "mesh.refine_begin < refine_end <= geometry.length when mesh.refinement > 1");
  }

  // fluid
  auto& f = c.fluid;
  f.rho = r.number("fluid", "rho", f.rho);
  f.eta = r.number("fluid", "eta", f.eta);
  f.convection = r.boolean("fluid", "convection", f.convection);
  f.supg = r.boolean("fluid", "supg", f.supg);
  f.pressure_stabilisation = r.number("fluid", "pressure_stabilisation", f.pressure_stabilisation);
  f.refactorisation_interval =
      static_cast<int>(r.integer("fluid", "refactorisation_interval", f.refactorisation_interval));
  r.positive("fluid", "rho", f.rho);
  r.positive("fluid", "eta", f.eta);
  r.at_least("fluid", "pressure_stabilisation", f.pressure_stabilisation, 0);
  r.at_least("fluid", "refactorisation_interval", f.refactorisation_interval, 1);

  // inlet
  auto& in = c.inlet;
  in.kind = parse_enum<InletKind>(r.text("inlet", "kind", name_of(in.kind)),
                                  {{"paper_pulse", InletKind::paper_pulse}, {"constant", InletKind::constant}});
  in.p0 = r.number("inlet", "p0", in.p0);
  in.t1 = r.number("inlet", "t1", in.t1);
  in.t2 = r.number("inlet", "t2", in.t2);
  in.t3 = r.number("inlet", "t3", in.t3);
  in.t4 = r.number("inlet", "t4", in.t4);
  in.pressure = r.number("inlet", "pressure", in.pressure);
  in.outlet_pressure = r.number("inlet", "outlet_pressure", in.outlet_pressure);
  r.positive("inlet", "t1", in.t1);
  if (!(in.t2 > in.t1)) r.fail("inlet", "t2", in.t2, "must be greater than inlet.t1 (" + num(in.t1) + ")");
  if (!(in.t3 >= in.t2)) r.fail("inlet", "t3", in.t3, "must be at least inlet.t2 (" + num(in.t2) + ")");
  if (!(in.t4 > in.t3)) r.fail("inlet", "t4", in.t4, "must be greater than inlet.t3 (" + num(in.t3) + ")");

  // valve
  auto& v = c.valve;
  v.mode = parse_enum<ValveMode>(r.text("valve", "mode", name_of(v.mode)), {{"none", ValveMode::none},
                                                                           {"free", ValveMode::free},
                                                                           {"fixed", ValveMode::fixed},
                                                                           {"prescribed", ValveMode::prescribed}});
  v.hinge_x = r.number("valve", "hinge_x", v.hinge_x);
  v.length = r.number("valve", "length", v.length);
  v.inertia = r.number("valve", "inertia", v.inertia);
  v.block_deg = r.number("valve", "block_deg", v.block_deg);
  v.max_deg = r.number("valve", "max_deg", v.max_deg);
  v.theta0_deg = r.number("valve", "theta0_deg", v.theta0_deg);
  v.fixed_deg = r.number("valve", "fixed_deg", v.fixed_deg);
  v.prescribed_times = r.numbers("valve", "prescribed_times", v.prescribed_times);
  v.prescribed_deg = r.numbers("valve", "prescribed_deg", v.prescribed_deg);
  r.in_range("valve", "hinge_x", v.hinge_x, 0, true, g.length, true, "inside the channel: 0 < hinge_x < geometry.length");
  const double wall = wall_height(g, v.hinge_x);
  v.hinge_y = r.number("valve", "hinge_y", wall);
  r.in_range("valve", "length", v.length, 0, true, g.height, true, "shorter than geometry.height");
  r.in_range("valve", "hinge_y", v.hinge_y, v.length, true, wall, false,
             "valve.length < hinge_y <= the wall height at hinge_x");
  r.positive("valve", "inertia", v.inertia);
  r.in_range("valve", "block_deg", v.block_deg, 0, true, 90, true);
  r.in_range("valve", "max_deg", v.max_deg, v.block_deg, true, 90, false, "valve.block_deg < max_deg <= 90");
  r.in_range("valve", "theta0_deg", v.theta0_deg, v.block_deg, false, v.max_deg, false,
             "between valve.block_deg and valve.max_deg");
  r.in_range("valve", "fixed_deg", v.fixed_deg, 0, true, 90, false);
  if (v.mode == ValveMode::prescribed) {
    const json times = v.prescribed_times, angles = v.prescribed_deg;
    if (v.prescribed_times.size() < 2)
      r.fail("valve", "prescribed_times", times, "needs at least 2 points for valve.mode prescribed");
    if (v.prescribed_deg.size() != v.prescribed_times.size())
      r.fail("valve", "prescribed_deg", angles,
             "must have as many values as valve.prescribed_times (" + std::to_string(v.prescribed_times.size()) + ")");
    if (v.prescribed_times[0] != 0) r.fail("valve", "prescribed_times", times, "must start at 0", "0");
    for (std::size_t i = 1; i < v.prescribed_times.size(); ++i)
      if (!(v.prescribed_times[i] > v.prescribed_times[i - 1]))
        r.fail("valve", "prescribed_times", times,
               "must be greater than the previous time (" + num(v.prescribed_times[i - 1]) + ")", std::to_string(i));
    for (std::size_t i = 0; i < v.prescribed_deg.size(); ++i)
      if (!(v.prescribed_deg[i] > 0 && v.prescribed_deg[i] <= 90))
        r.fail("valve", "prescribed_deg", angles, "must lie in (0, 90]", std::to_string(i));
  }

  // coupling
  auto& cp = c.coupling;
  cp.scheme = parse_enum<CouplingSchemeKind>(
      r.text("coupling", "scheme", name_of(cp.scheme)),
      {{"implicit", CouplingSchemeKind::implicit}, {"geometry_explicit", CouplingSchemeKind::geometry_explicit}});
  cp.acceleration = parse_enum<AccelerationKind>(r.text("coupling", "acceleration", name_of(cp.acceleration)),
                                                 {{"aitken", AccelerationKind::aitken}, {"constant", AccelerationKind::constant}});
  cp.relaxation = r.number("coupling", "relaxation", cp.relaxation);
  cp.tolerance = r.number("coupling", "tolerance", cp.tolerance);
  cp.absolute_tolerance = r.number("coupling", "absolute_tolerance", cp.absolute_tolerance);
  cp.max_iterations = static_cast<int>(r.integer("coupling", "max_iterations", cp.max_iterations));
  r.in_range("coupling", "relaxation", cp.relaxation, 0, true, 1, false);
  r.positive("coupling", "tolerance", cp.tolerance);
  r.positive("coupling", "absolute_tolerance", cp.absolute_tolerance);
  r.at_least("coupling", "max_iterations", cp.max_iterations, 1);

  // time
  auto& t = c.time;
  t.mode = parse_enum<TimeMode>(r.text("time", "mode", name_of(t.mode)),
                                {{"transient", TimeMode::transient}, {"steady", TimeMode::steady}});
  t.dt = r.number("time", "dt", t.dt);
  t.cycles = static_cast<int>(r.integer("time", "cycles", t.cycles));
  r.in_range("time", "dt", t.dt, 0, true, 0.1, false);
  r.at_least("time", "cycles", t.cycles, 1);
  const json* t_end = r.find("time", "t_end");
  if (t.mode == TimeMode::steady) {
    if (f.convection) r.fail("fluid", "convection", true, "must be false for time.mode \"steady\" (a Stokes solve)");
    if (v.mode != ValveMode::fixed && v.mode != ValveMode::none)
      r.fail("valve", "mode", name_of(v.mode), "must be \"fixed\" or \"none\" for time.mode \"steady\"");
    if (in.kind != InletKind::constant)
      r.fail("inlet", "kind", name_of(in.kind), "must be \"constant\" for time.mode \"steady\"");
    if (t_end && t_end->get<double>() != 0) r.fail("time", "t_end", *t_end, "must be 0 (or absent) for time.mode \"steady\"");
    t.t_end = 0;
  } else if (in.kind == InletKind::paper_pulse) {
    const double derived = t.cycles * in.t4;
    if (t_end && std::abs(t_end->get<double>() - derived) > 1e-9 * derived)
      r.fail("time", "t_end", *t_end,
             "is derived for a paper pulse: time.cycles × inlet.t4 = " + num(derived) + " (remove it or change time.cycles)");
    t.t_end = derived;
  } else {
    if (!t_end) r.missing("time", "t_end", "required (> 0) for a transient run with inlet.kind \"constant\"");
    t.t_end = t_end->get<double>();
    r.positive("time", "t_end", t.t_end);
  }

  // sections
  auto& s = c.sections;
  s.ventricle_x = r.number("sections", "ventricle_x", s.ventricle_x);
  s.aorta_x = r.number("sections", "aorta_x", s.aorta_x);
  if (const json* d = r.find("sections", "doppler_x"); d && !d->is_null()) s.doppler_x = d->get<double>();
  s.spacing = r.number("sections", "spacing", s.spacing);
  s.samples = static_cast<int>(r.integer("sections", "samples", s.samples));
  r.in_range("sections", "ventricle_x", s.ventricle_x, 0, true, v.hinge_x, true, "upstream of valve.hinge_x");
  r.in_range("sections", "aorta_x", s.aorta_x, v.hinge_x + v.length, true, g.length, true,
             "valve.hinge_x + valve.length < aorta_x < geometry.length");
  if (s.doppler_x) r.in_range("sections", "doppler_x", *s.doppler_x, 0, true, g.length, true, "inside the channel");
  r.in_range("sections", "spacing", s.spacing, 0, true, 1, false);
  if (s.samples != 0 && s.samples < 3) r.fail("sections", "samples", s.samples, "must be 0 (automatic) or at least 3");

  // output
  auto& o = c.output;
  if (r.given("output", "snapshot_times")) {
    o.snapshot_times = r.numbers("output", "snapshot_times", {});
  } else if (t.mode == TimeMode::steady) {
    o.snapshot_times = {};
  } else if (in.kind == InletKind::paper_pulse) {
    const double start = t.t_end - in.t4;  // the last cycle
    o.snapshot_times = {start + 0.3125 * in.t4, start + 0.8125 * in.t4, t.t_end};
  } else {
    o.snapshot_times = {t.t_end};
  }
  o.checkpoint_every = static_cast<long>(r.integer("output", "checkpoint_every", o.checkpoint_every));
  const json snapshots = o.snapshot_times;
  const double end_slack = 1e-9 * std::max(1.0, t.t_end);
  for (std::size_t i = 0; i < o.snapshot_times.size(); ++i) {
    const double x = o.snapshot_times[i];
    if (!(x >= 0 && x <= t.t_end + end_slack))
      r.fail("output", "snapshot_times", snapshots, "must lie in [0, time.t_end] = [0, " + num(t.t_end) + "]",
             std::to_string(i));
    if (i > 0 && !(x > o.snapshot_times[i - 1]))
      r.fail("output", "snapshot_times", snapshots,
             "must be greater than the previous time (" + num(o.snapshot_times[i - 1]) + ")", std::to_string(i));
  }
  r.at_least("output", "checkpoint_every", static_cast<double>(o.checkpoint_every), 0);

  // limits
  c.limits.wall_time_s = r.number("limits", "wall_time_s", c.limits.wall_time_s);
  r.positive("limits", "wall_time_s", c.limits.wall_time_s);
  return c;
}

nlohmann::json to_json_impl(const CaseConfig& c) {
  json j;
  const auto& g = c.geometry;
  j["geometry"] = {{"length", g.length},           {"height", g.height},
                   {"sinus", g.sinus},             {"sinus_start", g.sinus_start},
                   {"sinus_length", g.sinus_length}, {"sinus_amplitude", g.sinus_amplitude}};
  const auto& m = c.mesh;
  j["mesh"] = {{"h", m.h}, {"refine_begin", m.refine_begin}, {"refine_end", m.refine_end}, {"refinement", m.refinement}};
  const auto& f = c.fluid;
  j["fluid"] = {{"rho", f.rho},
                {"eta", f.eta},
                {"convection", f.convection},
                {"supg", f.supg},
                {"pressure_stabilisation", f.pressure_stabilisation},
                {"refactorisation_interval", f.refactorisation_interval}};
  const auto& in = c.inlet;
  j["inlet"] = {{"kind", name_of(in.kind)}, {"p0", in.p0},         {"t1", in.t1},
                {"t2", in.t2},              {"t3", in.t3},         {"t4", in.t4},
                {"pressure", in.pressure},  {"outlet_pressure", in.outlet_pressure}};
  const auto& v = c.valve;
  j["valve"] = {{"mode", name_of(v.mode)},
                {"hinge_x", v.hinge_x},
                {"hinge_y", v.hinge_y},
                {"length", v.length},
                {"inertia", v.inertia},
                {"block_deg", v.block_deg},
                {"max_deg", v.max_deg},
                {"theta0_deg", v.theta0_deg},
                {"fixed_deg", v.fixed_deg},
                {"prescribed_times", v.prescribed_times},
                {"prescribed_deg", v.prescribed_deg}};
  const auto& cp = c.coupling;
  j["coupling"] = {{"scheme", name_of(cp.scheme)},
                   {"acceleration", name_of(cp.acceleration)},
                   {"relaxation", cp.relaxation},
                   {"tolerance", cp.tolerance},
                   {"absolute_tolerance", cp.absolute_tolerance},
                   {"max_iterations", cp.max_iterations}};
  const auto& t = c.time;
  j["time"] = {{"mode", name_of(t.mode)}, {"dt", t.dt}, {"cycles", t.cycles}, {"t_end", t.t_end}};
  const auto& s = c.sections;
  j["sections"] = {{"ventricle_x", s.ventricle_x},
                   {"aorta_x", s.aorta_x},
                   {"doppler_x", s.doppler_x ? json(*s.doppler_x) : json(nullptr)},
                   {"spacing", s.spacing},
                   {"samples", s.samples}};
  j["output"] = {{"snapshot_times", c.output.snapshot_times}, {"checkpoint_every", c.output.checkpoint_every}};
  j["limits"] = {{"wall_time_s", c.limits.wall_time_s}};
  return j;
}

}  // namespace detail

nlohmann::json to_json(const CaseConfig& config) { return detail::to_json_impl(config); }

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
