// The ranking guard: Spearman's rho on known samples, strict monotonicity beyond the tie
// tolerance, and every way a ranking breaks (wrong direction, a tie, a failed case, NaN).
#include <gtest/gtest.h>

#include <cmath>

#include "study/ranking.hpp"

using namespace study;

namespace {

std::vector<CaseValues> three_cases(double a, double b, double c) {
  return {{"mild", 1.0, true, {{"q", a}, {"el_true", 1.0}}},
          {"severe", 3.0, true, {{"q", c}, {"el_true", 3.0}}},  // out of grade order on purpose
          {"moderate", 2.0, true, {{"q", b}, {"el_true", 2.0}}}};
}

RankingCheck check(Direction d, double tolerance = 0.01) {
  return {"q", d, {"mild", "moderate", "severe"}, tolerance};
}

}  // namespace

TEST(Ranking, OrdersByGradeAndAcceptsAStrictTrend) {
  const RankingResult r = evaluate_ranking(check(Direction::increasing), three_cases(1.0, 2.0, 4.0));
  EXPECT_TRUE(r.monotone);
  EXPECT_TRUE(r.broken.empty());
  EXPECT_EQ(r.cases, (std::vector<std::string>{"mild", "moderate", "severe"}));
  EXPECT_EQ(r.values, (std::vector<double>{1.0, 2.0, 4.0}));
  EXPECT_DOUBLE_EQ(*r.spearman_el_true, 1.0);
  EXPECT_TRUE(evaluate_ranking(check(Direction::decreasing), three_cases(4.0, 2.0, 1.0)).monotone);
}

TEST(Ranking, BreaksOnTheWrongDirectionAndNamesThePair) {
  const RankingResult r = evaluate_ranking(check(Direction::increasing), three_cases(1.0, 3.0, 2.0));
  EXPECT_FALSE(r.monotone);
  ASSERT_EQ(r.broken.size(), 1u);
  EXPECT_NE(r.broken[0].find("moderate"), std::string::npos);
  EXPECT_NE(r.broken[0].find("severe"), std::string::npos);
  EXPECT_DOUBLE_EQ(*r.spearman_el_true, 0.5);  // ranks (1, 3, 2) against (1, 2, 3)
}

TEST(Ranking, ATieWithinTheToleranceIsBroken) {
  // 1.0 -> 1.005 is +0.5 %: below a 1 % tolerance (broken), above a 0.1 % one (holds).
  EXPECT_FALSE(evaluate_ranking(check(Direction::increasing, 0.01), three_cases(1.0, 1.005, 2.0)).monotone);
  EXPECT_TRUE(evaluate_ranking(check(Direction::increasing, 0.001), three_cases(1.0, 1.005, 2.0)).monotone);
  EXPECT_FALSE(evaluate_ranking(check(Direction::increasing, 0.0), three_cases(1.0, 1.0, 2.0)).monotone);
}

TEST(Ranking, AFailedCaseOrAnUndefinedValueBreaksIt) {
  auto cases = three_cases(1.0, 2.0, 3.0);
  cases[2].complete = false;
  RankingResult r = evaluate_ranking(check(Direction::increasing), cases);
  EXPECT_FALSE(r.monotone);
  EXPECT_NE(r.broken.at(0).find("moderate did not complete"), std::string::npos);
  cases = three_cases(1.0, NAN, 3.0);
  r = evaluate_ranking(check(Direction::increasing), cases);
  EXPECT_FALSE(r.monotone);
  EXPECT_NE(r.broken.at(0).find("undefined"), std::string::npos);
}
