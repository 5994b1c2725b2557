#include "study/findings.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "indices/agreement.hpp"
#include "study/agreement.hpp"

namespace study {

using nlohmann::json;

namespace {

constexpr const char* kAorta = "geometry.aorta_height";
constexpr const char* kFlow = "inlet.stroke_volume";

struct Case {
  const CaseValues* values;
  std::map<std::string, json> leaves;
  double get(const std::string& q) const {
    const auto it = values->quantities.find(q);
    return it == values->quantities.end() ? NAN : it->second;
  }
};

void flatten(const json& j, const std::string& prefix, std::map<std::string, json>& out) {
  if (!j.is_object()) {
    out[prefix] = j;
    return;
  }
  for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
}

// The complete graded cases grouped by every factor but `target`, each group ordered by target.
std::vector<std::pair<std::string, std::vector<const Case*>>> groups_along(const std::vector<Case>& cases,
                                                                           const std::vector<Factor>& factors,
                                                                           const Factor& target) {
  std::vector<std::pair<std::string, std::vector<const Case*>>> groups;
  for (const Case& c : cases) {
    std::string label;
    for (const Factor& f : factors)
      if (f.path != target.path) label += (label.empty() ? "" : ", ") + f.path + " = " + c.leaves.at(f.path).dump();
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == label; });
    if (it == groups.end()) it = groups.insert(groups.end(), {label, {}});
    it->second.push_back(&c);
  }
  for (auto& g : groups)
    std::sort(g.second.begin(), g.second.end(), [&](const Case* a, const Case* b) {
      return a->leaves.at(target.path).get<double>() < b->leaves.at(target.path).get<double>();
    });
  return groups;
}

const Factor* find_factor(const std::vector<Factor>& factors, const std::string& path) {
  for (const Factor& f : factors)
    if (f.path == path || std::find(f.aliases.begin(), f.aliases.end(), path) != f.aliases.end()) return &f;
  return nullptr;
}

json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? json(x) : json(nullptr));
  return a;
}

json not_applicable(const std::string& question, const std::string& why) {
  return {{"question", question}, {"applicable", false}, {"reason", why}};
}

// Sign of the trend of y along the group: +1 increasing, -1 decreasing (every step beyond a 1 %
// tie), 0 otherwise.
int trend(const std::vector<double>& y) {
  int s = 0;
  for (std::size_t k = 0; k + 1 < y.size(); ++k) {
    const double d = y[k + 1] - y[k];
    if (!std::isfinite(d) || !(std::abs(d) > 0.01 * std::max(std::abs(y[k]), std::abs(y[k + 1])))) return 0;
    const int step = d > 0 ? 1 : -1;
    if (s != 0 && step != s) return 0;
    s = step;
  }
  return s;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double relative_spread(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY, sum = 0;
  for (double x : v) {
    if (!std::isfinite(x)) return NAN;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    sum += x;
  }
  return v.empty() || sum == 0 ? NAN : (hi - lo) / (sum / static_cast<double>(v.size()));
}

json pressure_recovery(const std::vector<Case>& cases, const std::vector<Factor>& factors) {
  const std::string q = "does Doppler − net gradient (pressure recovery) grow as the aorta narrows?";
  const Factor* aorta = find_factor(factors, kAorta);
  if (!aorta) return not_applicable(q, std::string(kAorta) + " is not varied");
  json groups = json::array();
  int holds = 0, counted = 0;
  for (const auto& [label, members] : groups_along(cases, factors, *aorta)) {
    if (members.size() < 2) continue;
    std::vector<double> size, difference;
    for (const Case* c : members) {
      size.push_back(c->leaves.at(aorta->path).get<double>());
      difference.push_back(c->get("tpg_doppler_mean") - c->get("tpg_net_mean"));
    }
    const int t = trend(difference);
    ++counted;
    if (t < 0) ++holds;
    groups.push_back({{"slice", label}, {"aorta_height", numbers(size)}, {"doppler_minus_net", numbers(difference)},
                      {"trend", t < 0 ? "grows as the aorta narrows" : t > 0 ? "shrinks as the aorta narrows" : "no clear trend"}});
  }
  return {{"question", q}, {"applicable", counted > 0}, {"groups_checked", counted}, {"groups_holding", holds},
          {"holds", counted > 0 && holds == counted}, {"groups", groups}};
}

json gorlin_flow(const std::vector<Case>& cases, const std::vector<Factor>& factors) {
  const std::string q = "does the Gorlin area move with the flow at a fixed valve?";
  const Factor* flow = find_factor(factors, kFlow);
  if (!flow) return not_applicable(q, std::string(kFlow) + " is not varied");
  json groups = json::array();
  std::vector<double> gorlin_spread, jet_spread;
  int increasing = 0, counted = 0;
  for (const auto& [label, members] : groups_along(cases, factors, *flow)) {
    if (members.size() < 2) continue;
    std::vector<double> sv, gorlin, jet;
    for (const Case* c : members) {
      sv.push_back(c->leaves.at(flow->path).get<double>());
      gorlin.push_back(c->get("eoa_gorlin_net"));
      jet.push_back(c->get("eoa_true_jet"));
    }
    ++counted;
    if (trend(gorlin) > 0) ++increasing;
    gorlin_spread.push_back(relative_spread(gorlin));
    jet_spread.push_back(relative_spread(jet));
    groups.push_back({{"slice", label}, {"stroke_volume", numbers(sv)}, {"eoa_gorlin_net", numbers(gorlin)},
                      {"eoa_true_jet", numbers(jet)}, {"gorlin_spread", numbers({gorlin_spread.back()})[0]},
                      {"true_jet_spread", numbers({jet_spread.back()})[0]}});
  }
  const double g = median(gorlin_spread), j = median(jet_spread);
  return {{"question", q},
          {"applicable", counted > 0},
          {"groups_checked", counted},
          {"groups_gorlin_increasing_with_flow", increasing},
          {"median_gorlin_spread", numbers({g})[0]},
          {"median_true_jet_spread", numbers({j})[0]},
          {"holds", counted > 0 && std::isfinite(g) && std::isfinite(j) && g > j},
          {"groups", groups}};
}

json elco_bias(const std::vector<Case>& cases, const std::vector<Factor>& factors) {
  const std::string q = "does ELCo order the cases by the truth better than the Doppler EOA when the aorta size varies?";
  if (!find_factor(factors, kAorta)) return not_applicable(q, std::string(kAorta) + " is not varied");
  std::vector<double> truth, eoa, elco;
  for (const Case& c : cases) {  // the cases where both are defined (ELCo is not when EOA >= A_A)
    const double t = c.get("el_true"), a = c.get("eoa_doppler"), e = c.get("elco");
    if (!std::isfinite(t) || !std::isfinite(a) || !std::isfinite(e)) continue;
    truth.push_back(t);
    eoa.push_back(a);
    elco.push_back(e);
  }
  const auto d_eoa = indices::discordant_pairs(truth, eoa, -1, 0.01);
  const auto d_elco = indices::discordant_pairs(truth, elco, -1, 0.01);
  const auto k_eoa = indices::kendall_tau_b(truth, eoa), k_elco = indices::kendall_tau_b(truth, elco);
  auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  return {{"question", q},
          {"applicable", d_eoa.pairs > 0},
          {"pairs", d_eoa.pairs},
          {"discordant_eoa_doppler", d_eoa.discordant.size()},
          {"discordant_elco", d_elco.discordant.size()},
          {"kendall_eoa_doppler", opt(k_eoa)},
          {"kendall_elco", opt(k_elco)},
          // Kendall's tau-b, not the discordant count: an index blind to the aorta ties the cases
          // it cannot tell apart, which tau-b counts against it and the discordant count does not.
          {"holds", k_eoa && k_elco && -*k_elco > -*k_eoa}};
}

}  // namespace

json findings_json(const Protocol& protocol, const std::vector<CaseValues>& values) {
  std::vector<const CaseSpec*> specs;
  std::vector<Case> cases;
  for (std::size_t i = 0; i < protocol.cases.size() && i < values.size(); ++i) {
    if (!protocol.cases[i].grade) continue;
    specs.push_back(&protocol.cases[i]);
    if (!values[i].complete) continue;
    Case c{&values[i], {}};
    flatten(protocol.cases[i].resolved, "", c.leaves);
    cases.push_back(std::move(c));
  }
  const std::vector<Factor> factors = find_factors(specs, protocol.source);
  return {{"pressure_recovery", pressure_recovery(cases, factors)},
          {"gorlin_flow", gorlin_flow(cases, factors)},
          {"elco_aorta", elco_bias(cases, factors)}};
}

}  // namespace study
