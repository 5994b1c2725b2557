#include "study/agreement.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "indices/agreement.hpp"
#include "study/json_io.hpp"

namespace study {

using nlohmann::json;

namespace {

constexpr std::size_t kListedPairs = 25;  // discordant pairs listed per index and slice

void flatten(const json& j, const std::string& prefix, std::map<std::string, json>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
  } else {
    out[prefix] = j;
  }
}

json optional_number(const std::optional<double>& v) { return v && std::isfinite(*v) ? json(*v) : json(nullptr); }


// The statistics of one index over one set of cases.
json statistics(const std::vector<const CaseValues*>& cases, const std::string& quantity, int sign, double tie) {
  std::vector<double> truth, index;
  indices::PairUncertainty bars;
  std::vector<const CaseValues*> used;
  auto get = [](const std::map<std::string, double>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? NAN : it->second;
  };
  for (const CaseValues* c : cases) {
    const double tv = get(c->quantities, "el_true"), xv = get(c->quantities, quantity);
    if (!std::isfinite(tv) || !std::isfinite(xv)) continue;
    truth.push_back(tv);
    index.push_back(xv);
    bars.truth.push_back(get(c->uncertainty, "el_true"));
    bars.index.push_back(get(c->uncertainty, quantity));
    used.push_back(c);
  }
  const indices::Discordance d = indices::discordant_pairs(truth, index, sign, tie, bars);
  json pairs = json::array();
  for (const auto& p : d.discordant) {
    if (pairs.size() == kListedPairs) break;
    pairs.push_back({{"cases", {used[p.i]->name, used[p.j]->name}},
                     {"el_true", {truth[p.i], truth[p.j]}},
                     {"index", {index[p.i], index[p.j]}},
                     {"beyond_uncertainty", p.beyond_uncertainty}});
  }
  json fit = nullptr;
  if (const auto f = indices::fit_line(truth, index))
    fit = {{"intercept", number_or_null(f->intercept)}, {"slope", number_or_null(f->slope)}, {"r2", number_or_null(f->r2)}};
  return {{"n", truth.size()},
          {"spearman", optional_number(indices::spearman(truth, index))},
          {"kendall", optional_number(indices::kendall_tau_b(truth, index))},
          {"pairs", d.pairs},
          {"discordant", d.discordant.size()},
          {"discordant_fraction", d.pairs ? json(d.fraction()) : json(nullptr)},
          {"discordant_beyond_uncertainty", d.beyond_uncertainty},
          {"discordant_pairs", pairs},
          {"fit", fit}};
}

}  // namespace

std::vector<Factor> find_factors(const std::vector<const CaseSpec*>& cases, const json& source) {
  std::set<std::string> swept;
  if (source.contains("sweep") && source["sweep"].is_object() && source["sweep"].contains("parameters") &&
      source["sweep"]["parameters"].is_object())
    for (const auto& [k, v] : source["sweep"]["parameters"].items()) swept.insert(k);
  std::vector<std::map<std::string, json>> leaves;
  for (const CaseSpec* c : cases) flatten(c->resolved, "", leaves.emplace_back());
  // Each varying key's partition: the index of each case's value among the distinct values.
  std::map<std::vector<std::size_t>, Factor> by_partition;
  std::vector<std::vector<std::size_t>> order;  // partitions in key order, for a stable output
  if (leaves.empty()) return {};
  for (const auto& [path, first] : leaves.front()) {
    if (path == "output.snapshot_times") continue;  // requests, not physics
    std::vector<json> distinct;
    std::vector<std::size_t> partition;
    for (const auto& l : leaves) {
      const auto it = l.find(path);
      const json v = it == l.end() ? json(nullptr) : it->second;
      auto d = std::find(distinct.begin(), distinct.end(), v);
      if (d == distinct.end()) d = distinct.insert(distinct.end(), v);
      partition.push_back(static_cast<std::size_t>(d - distinct.begin()));
    }
    if (distinct.size() < 2) continue;
    auto [it, inserted] = by_partition.try_emplace(partition, Factor{path, {}, distinct});
    if (inserted) {
      order.push_back(partition);
      continue;
    }
    Factor& f = it->second;
    const bool better = (swept.count(path) && !swept.count(f.path)) ||
                        (swept.count(path) == swept.count(f.path) && path.size() < f.path.size());
    if (better) {
      f.aliases.push_back(f.path);
      f.path = path;
      f.values = distinct;
    } else {
      f.aliases.push_back(path);
    }
  }
  std::vector<Factor> factors;
  for (const auto& p : order) factors.push_back(by_partition.at(p));
  return factors;
}

json agreement_json(const Protocol& protocol, const std::vector<CaseValues>& values, double tie) {
  std::vector<const CaseSpec*> specs;
  std::vector<const CaseValues*> graded;
  for (std::size_t i = 0; i < protocol.cases.size() && i < values.size(); ++i)
    if (protocol.cases[i].grade) {
      specs.push_back(&protocol.cases[i]);
      graded.push_back(&values[i]);
    }
  const std::vector<Factor> factors = find_factors(specs, protocol.source);
  json factor_list = json::array();
  for (const Factor& f : factors) factor_list.push_back({{"path", f.path}, {"aliases", f.aliases}, {"values", f.values}});

  // The cases of each slice: one value of one factor (only when there are several factors, else
  // a slice is a single case).
  struct Slice {
    std::string factor;
    json value;
    std::vector<const CaseValues*> cases;
  };
  std::vector<Slice> slices;
  if (factors.size() > 1)
    for (const Factor& f : factors)
      for (const json& v : f.values) {
        Slice s{f.path, v, {}};
        for (std::size_t i = 0; i < specs.size(); ++i) {
          std::map<std::string, json> leaves;
          flatten(specs[i]->resolved, "", leaves);
          if (leaves[f.path] == v) s.cases.push_back(graded[i]);
        }
        slices.push_back(std::move(s));
      }

  std::vector<const CaseValues*> complete;
  for (const CaseValues* c : graded)
    if (c->complete) complete.push_back(c);
  json list = json::array();
  std::set<std::string> seen;
  for (const RankingCheck& check : protocol.checks) {
    if (check.quantity == "el_true" || !seen.insert(check.quantity).second) continue;
    const int sign = check.expected == Direction::increasing ? +1 : -1;
    json by_slice = json::array();
    for (const Slice& s : slices) {
      std::vector<const CaseValues*> in;
      for (const CaseValues* c : s.cases)
        if (c->complete) in.push_back(c);
      json entry = statistics(in, check.quantity, sign, tie);
      entry["factor"] = s.factor;
      entry["value"] = s.value;
      by_slice.push_back(std::move(entry));
    }
    list.push_back({{"quantity", check.quantity},
                    {"expected", sign > 0 ? "increasing" : "decreasing"},
                    {"overall", statistics(complete, check.quantity, sign, tie)},
                    {"slices", by_slice}});
  }
  return {{"truth", "el_true"}, {"tie_tolerance", tie}, {"factors", factor_list}, {"indices", list}};
}

}  // namespace study
