#include "study/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/common/errors.hpp"
#include "indices/agreement.hpp"

namespace study {

RankingResult evaluate_ranking(const RankingCheck& check, const std::vector<CaseValues>& cases) {
  RankingResult r;
  r.check = check;
  std::vector<const CaseValues*> chosen;
  for (const std::string& name : check.cases) {
    const auto found = std::find_if(cases.begin(), cases.end(), [&](const CaseValues& c) { return c.name == name; });
    if (found == cases.end() || !found->complete) {
      r.broken.push_back("case " + name + " did not complete");
      continue;
    }
    chosen.push_back(&*found);
  }
  std::stable_sort(chosen.begin(), chosen.end(), [](const CaseValues* a, const CaseValues* b) { return *a->grade < *b->grade; });
  std::vector<double> truth, error_bar;
  for (const CaseValues* c : chosen) {
    const auto u = c->uncertainty.find(check.quantity);
    error_bar.push_back(u == c->uncertainty.end() ? NAN : u->second);
    r.cases.push_back(c->name);
    r.grades.push_back(*c->grade);
    const auto value = c->quantities.find(check.quantity);
    r.values.push_back(value == c->quantities.end() ? NAN : value->second);
    const auto el = c->quantities.find("el_true");
    truth.push_back(el == c->quantities.end() ? NAN : el->second);
    if (!std::isfinite(r.values.back())) r.broken.push_back(check.quantity + " undefined for case " + c->name);
  }
  const double sign = check.expected == Direction::increasing ? 1.0 : -1.0;
  for (std::size_t k = 0; k + 1 < r.values.size(); ++k) {
    const double a = r.values[k], b = r.values[k + 1];
    if (!std::isfinite(a) || !std::isfinite(b) || r.grades[k] == r.grades[k + 1]) continue;
    const double step = sign * (b - a);
    if (!(step > check.tie_tolerance * std::max(std::abs(a), std::abs(b)))) {
      const std::string pair = check.quantity + ": " + r.cases[k] + " (grade " + engine::to_text(r.grades[k]) + ") = " +
                               engine::to_text(a) + " -> " + r.cases[k + 1] + " (grade " +
                               engine::to_text(r.grades[k + 1]) + ") = " + engine::to_text(b) + ", expected " +
                               (sign > 0 ? "an increase" : "a decrease") + " beyond " +
                               engine::to_text(100.0 * check.tie_tolerance) + " %";
      const double bars = error_bar[k] + error_bar[k + 1];
      if (std::isfinite(bars) && std::abs(b - a) <= bars)
        r.within_uncertainty.push_back(pair + " (within the error bars ±" + engine::to_text(bars) + ")");
      else
        r.broken.push_back(pair);
    }
  }
  r.monotone = r.broken.empty() && r.values.size() >= 2;
  if (r.values.size() < 2 && r.broken.empty()) r.broken.push_back(check.quantity + ": fewer than two complete cases");
  r.spearman_el_true = indices::spearman(r.values, truth);
  return r;
}

}  // namespace study
