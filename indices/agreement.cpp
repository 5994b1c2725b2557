#include "indices/agreement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace indices {

namespace {

void same_size(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  if (a.size() != b.size())
    throw std::invalid_argument(std::string(what) + ": samples of different sizes (" + std::to_string(a.size()) +
                                " and " + std::to_string(b.size()) + ")");
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

int sign_of(double x) { return (x > 0) - (x < 0); }

}  // namespace

std::vector<double> average_ranks(const std::vector<double>& v) {
  if (!all_finite(v)) throw std::invalid_argument("average_ranks: non-finite value");
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return v[i] < v[j]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return r;
}

std::optional<double> spearman(const std::vector<double>& a, const std::vector<double>& b) {
  same_size(a, b, "spearman");
  if (a.size() < 3 || !all_finite(a) || !all_finite(b)) return std::nullopt;
  const std::vector<double> ra = average_ranks(a), rb = average_ranks(b);
  const double mean = (static_cast<double>(a.size()) + 1.0) / 2.0;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  if (saa == 0 || sbb == 0) return std::nullopt;
  return sab / std::sqrt(saa * sbb);
}

std::optional<double> kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b) {
  same_size(a, b, "kendall_tau_b");
  if (a.size() < 3 || !all_finite(a) || !all_finite(b)) return std::nullopt;
  // O(n^2): sweeps hold tens to hundreds of cases.
  double concordant = 0, discordant = 0, ties_a = 0, ties_b = 0, pairs = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j) {
      const int sa = sign_of(a[j] - a[i]), sb = sign_of(b[j] - b[i]);
      pairs += 1;
      if (sa == 0) ties_a += 1;
      if (sb == 0) ties_b += 1;
      if (sa * sb > 0) concordant += 1;
      if (sa * sb < 0) discordant += 1;
    }
  const double denominator = std::sqrt((pairs - ties_a) * (pairs - ties_b));
  if (denominator == 0) return std::nullopt;
  return (concordant - discordant) / denominator;
}

Discordance discordant_pairs(const std::vector<double>& truth, const std::vector<double>& index, int sign,
                             double tie, const PairUncertainty& uncertainty) {
  same_size(truth, index, "discordant_pairs");
  if (sign != 1 && sign != -1) throw std::invalid_argument("discordant_pairs: sign must be +1 or -1");
  if (!(tie >= 0)) throw std::invalid_argument("discordant_pairs: tie tolerance must be >= 0");
  if (!uncertainty.truth.empty()) same_size(truth, uncertainty.truth, "discordant_pairs (truth uncertainty)");
  if (!uncertainty.index.empty()) same_size(index, uncertainty.index, "discordant_pairs (index uncertainty)");
  auto u = [](const std::vector<double>& v, std::size_t i) {
    return v.empty() || !std::isfinite(v[i]) ? 0.0 : std::abs(v[i]);
  };
  Discordance d;
  for (std::size_t i = 0; i < truth.size(); ++i)
    for (std::size_t j = i + 1; j < truth.size(); ++j) {
      const double ti = truth[i], tj = truth[j], xi = index[i], xj = index[j];
      if (!std::isfinite(ti) || !std::isfinite(tj) || !std::isfinite(xi) || !std::isfinite(xj)) continue;
      const double dt = tj - ti, dx = xj - xi;
      if (!(std::abs(dt) > tie * std::max(std::abs(ti), std::abs(tj)))) continue;
      ++d.pairs;
      if (sign_of(sign * dx) * sign_of(dt) >= 0) continue;
      if (!(std::abs(dx) > tie * std::max(std::abs(xi), std::abs(xj)))) continue;
      DiscordantPair p{i, j, true};
      p.beyond_uncertainty = std::abs(dt) > u(uncertainty.truth, i) + u(uncertainty.truth, j) &&
                             std::abs(dx) > u(uncertainty.index, i) + u(uncertainty.index, j);
      if (p.beyond_uncertainty) ++d.beyond_uncertainty;
      d.discordant.push_back(p);
    }
  return d;
}

std::optional<LinearFit> fit_line(const std::vector<double>& truth, const std::vector<double>& index) {
  same_size(truth, index, "fit_line");
  std::vector<double> x, y;
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (std::isfinite(truth[i]) && std::isfinite(index[i])) {
      x.push_back(truth[i]);
      y.push_back(index[i]);
    }
  if (x.size() < 2) return std::nullopt;
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx == 0) return std::nullopt;
  LinearFit f;
  f.n = x.size();
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ss_res = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (f.intercept + f.slope * x[i]);
    ss_res += r * r;
  }
  f.r2 = syy > 0 ? 1.0 - ss_res / syy : 1.0;
  return f;
}

}  // namespace indices
