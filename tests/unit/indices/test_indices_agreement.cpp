// indices/agreement: rank correlations, discordant pairs and the fitted line on hand-computed
// samples. Tolerances: 1e-15 absolute where the value is a ratio of small integers computed in a
// few operations.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "indices/agreement.hpp"

using namespace indices;

TEST(Spearman, KnownValues) {
  // a = (1, 2, 2, 3) -> ranks (1, 2.5, 2.5, 4); b = (1, 3, 2, 4) -> ranks (1, 3, 2, 4):
  // rho = sum (ra - 2.5)(rb - 2.5) / sqrt(sum (ra - 2.5)^2 sum (rb - 2.5)^2) = 4.5 / sqrt(4.5 * 5).
  EXPECT_DOUBLE_EQ(*spearman({1, 2, 3}, {10, 20, 30}), 1.0);
  EXPECT_DOUBLE_EQ(*spearman({1, 2, 3}, {3, 2, 1}), -1.0);
  EXPECT_NEAR(*spearman({1, 2, 2, 3}, {1, 3, 2, 4}), 4.5 / std::sqrt(4.5 * 5.0), 1e-15);
  EXPECT_FALSE(spearman({1, 2}, {1, 2}).has_value());        // too few
  EXPECT_FALSE(spearman({1, 1, 1}, {1, 2, 3}).has_value());  // constant
  EXPECT_FALSE(spearman({1, NAN, 3}, {1, 2, 3}).has_value());
  EXPECT_THROW(spearman({1, 2, 3}, {1, 2}), std::invalid_argument);
}

TEST(Kendall, TauBCountsConcordantDiscordantAndTiedPairs) {
  EXPECT_DOUBLE_EQ(*kendall_tau_b({1, 2, 3, 4}, {1, 2, 3, 4}), 1.0);
  EXPECT_DOUBLE_EQ(*kendall_tau_b({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  // (1,2,3,4) vs (1,3,2,4): pairs 6, one discordant (2,3): tau = (5 - 1) / 6.
  EXPECT_NEAR(*kendall_tau_b({1, 2, 3, 4}, {1, 3, 2, 4}), 4.0 / 6.0, 1e-15);
  // Ties: a = (1, 2, 2, 3), b = (1, 2, 3, 4): C = 5, D = 0, T_a = 1, T_b = 0:
  // tau_b = 5 / sqrt(5 * 6).
  EXPECT_NEAR(*kendall_tau_b({1, 2, 2, 3}, {1, 2, 3, 4}), 5.0 / std::sqrt(30.0), 1e-15);
  EXPECT_FALSE(kendall_tau_b({2, 2, 2}, {1, 2, 3}).has_value());
  EXPECT_FALSE(kendall_tau_b({1, 2}, {1, 2}).has_value());
}

TEST(Discordance, ListsThePairsTheIndexOrdersAgainstTheTruth) {
  // Truth 1 < 2 < 3 < 4; the index swaps cases 1 and 2: one discordant pair of six.
  const Discordance d = discordant_pairs({1, 2, 3, 4}, {10, 30, 20, 40}, +1, 0.0);
  EXPECT_EQ(d.pairs, 6u);
  ASSERT_EQ(d.discordant.size(), 1u);
  EXPECT_EQ(d.discordant[0].i, 1u);
  EXPECT_EQ(d.discordant[0].j, 2u);
  EXPECT_TRUE(d.discordant[0].beyond_uncertainty);
  EXPECT_NEAR(d.fraction(), 1.0 / 6.0, 1e-15);
  // An area falls with the loss: the same values with sign -1 make five pairs discordant.
  EXPECT_EQ(discordant_pairs({1, 2, 3, 4}, {10, 30, 20, 40}, -1, 0.0).discordant.size(), 5u);
}

TEST(Discordance, TiesAndErrorBarsAreNotMisorderings) {
  // Truth steps of 0.5 % are ties at a 1 % tolerance: no pair counts.
  EXPECT_EQ(discordant_pairs({100, 100.5}, {2, 1}, +1, 0.01).pairs, 0u);
  // An index step of 0.5 % against the truth is a tie of the index, not a misordering.
  const Discordance tie = discordant_pairs({100, 200}, {100, 99.5}, +1, 0.01);
  EXPECT_EQ(tie.pairs, 1u);
  EXPECT_TRUE(tie.discordant.empty());
  // A misordering of 10 (index) against error bars of +-8 per case: within uncertainty.
  PairUncertainty u{{1, 1}, {8, 8}};
  const Discordance within = discordant_pairs({100, 200}, {110, 100}, +1, 0.01, u);
  ASSERT_EQ(within.discordant.size(), 1u);
  EXPECT_FALSE(within.discordant[0].beyond_uncertainty);
  EXPECT_EQ(within.beyond_uncertainty, 0u);
  // Non-finite cases are skipped; bad arguments throw.
  EXPECT_EQ(discordant_pairs({1, NAN, 3}, {1, 2, 3}, +1, 0.0).pairs, 1u);
  EXPECT_THROW(discordant_pairs({1, 2}, {1, 2}, 0, 0.0), std::invalid_argument);
  EXPECT_THROW(discordant_pairs({1, 2}, {1, 2}, 1, -1.0), std::invalid_argument);
}

TEST(FitLine, RecoversALineAndItsGoodnessOfFit) {
  const auto f = fit_line({0, 1, 2, 3}, {1, 3, 5, 7});
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->slope, 2.0, 1e-15);
  EXPECT_NEAR(f->intercept, 1.0, 1e-15);
  EXPECT_NEAR(f->r2, 1.0, 1e-15);
  // y = (0, 2, 1): slope 0.5, intercept 0.5, SS_res = 1.5, SS_tot = 2: r2 = 0.25.
  const auto g = fit_line({0, 1, 2}, {0, 2, 1});
  EXPECT_NEAR(g->slope, 0.5, 1e-15);
  EXPECT_NEAR(g->intercept, 0.5, 1e-15);
  EXPECT_NEAR(g->r2, 0.25, 1e-15);
  EXPECT_FALSE(fit_line({1, 1}, {1, 2}).has_value());
  EXPECT_EQ(fit_line({0, 1, NAN}, {0, 1, 5})->n, 2u);
}
