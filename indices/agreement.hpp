#pragma once
// How well an index tracks the truth over a set of cases (issue "where the indices fail" §3):
// rank correlations (Spearman's rho, Kendall's tau-b), the case pairs the index orders opposite
// to the truth (discordant pairs), and the least-squares line index = a + b * truth. Pure
// functions on plain arrays; the study chooses the cases (a whole sweep or one slice of it).
#include <cstddef>
#include <optional>
#include <vector>

namespace indices {

// Average ranks (1-based; ties share the mean of their ranks). Throws for non-finite values.
std::vector<double> average_ranks(const std::vector<double>& v);

// Spearman's rho (Pearson correlation of the average ranks); empty for fewer than 3 values, a
// constant sample, or a non-finite value. Throws when the sizes differ.
std::optional<double> spearman(const std::vector<double>& a, const std::vector<double>& b);

// Kendall's tau-b = (C - D) / sqrt((n0 - T_a)(n0 - T_b)), n0 = n(n-1)/2, T = tied pairs within a
// sample (Kendall 1945); empty as for spearman. Throws when the sizes differ.
std::optional<double> kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b);

struct PairUncertainty {
  std::vector<double> truth, index;  // absolute uncertainty of each case's value (may be empty: none)
};

// A pair (i, j) the index orders opposite to the truth. "Beyond uncertainty" when both the truth
// step and the index step exceed the combined uncertainty of the two cases (u_i + u_j); otherwise
// the disagreement lies within the error bars.
struct DiscordantPair {
  std::size_t i = 0, j = 0;
  bool beyond_uncertainty = true;
};

struct Discordance {
  std::size_t pairs = 0;           // pairs that the truth separates (truth step beyond the tie tolerance)
  std::vector<DiscordantPair> discordant;
  std::size_t beyond_uncertainty = 0;  // discordant pairs beyond the error bars
  double fraction() const { return pairs ? static_cast<double>(discordant.size()) / pairs : 0.0; }
};

// sign = +1 when the index should grow with the truth (gradients, losses), -1 when it should fall
// (areas). A pair counts when |truth_j - truth_i| > tie * max(|truth_i|, |truth_j|); it is
// discordant when sign * (index_j - index_i) has the opposite sign of (truth_j - truth_i) and
// |index_j - index_i| > tie * max(|index_i|, |index_j|) (an index tie is not a misordering).
// Cases with a non-finite value are skipped. Throws for differing sizes, sign not ±1, tie < 0.
Discordance discordant_pairs(const std::vector<double>& truth, const std::vector<double>& index, int sign,
                             double tie, const PairUncertainty& uncertainty = {});

struct LinearFit {
  double intercept = 0, slope = 0, r2 = 0;
  std::size_t n = 0;
};

// Least squares index = intercept + slope * truth over the finite pairs; empty for fewer than 2
// finite pairs or a constant truth. r2 = 1 - SS_res / SS_tot (1 for a constant index on the line).
std::optional<LinearFit> fit_line(const std::vector<double>& truth, const std::vector<double>& index);

}  // namespace indices
