// The period of a response in inlet cycles (study/cycle_period.hpp), on indices.json objects built
// here: a steady response has period 1, an alternating one period 2 (each cycle agrees with the
// one two before, never with the one before), a drifting one neither, even when one pair two
// apart agrees by chance; the indices over two cycles (or more) are their means, reclassified.
#include <gtest/gtest.h>

#include <cmath>

#include "study/case_indices.hpp"
#include "study/cycle_period.hpp"

using namespace study;
using nlohmann::json;

namespace {

// An indices.json whose compared quantities (and those severity_of reads) all equal `value`.
json cycle_indices(double value, double begin = 0.0) {
  json quantities = json::object();
  for (const std::string& key : periodicity_quantities())
    quantities[key] = {{"value", value}, {"clinical", 2 * value}, {"minus", value - 1}, {"plus", value + 1}};
  for (const char* key : {"v_vc_peak", "tpg_doppler_mean", "eoa_doppler", "dvi"})
    quantities[key] = {{"value", value}, {"clinical", value}, {"minus", nullptr}, {"plus", nullptr}};
  return {{"last_cycle", {{"begin", begin}, {"end", begin + 0.8}}},
          {"areas", {{"ventricle", 2.0}}},
          {"quantities", quantities},
          {"dimensionless", {{"eoa_true_jet_over_av", value / 2}}},
          {"energy_cycle", {{"viscous", 10 * value}}},
          {"severity", json::object()},
          {"quality",
           {{"leakage_max", value}, {"energy_residual_max", 1e-10}, {"coupling_iterations_max", 3},
            {"coupling_iterations_mean", 2.0}, {"multiplier_condition_max", 5.0},
            {"aorta_plateau", {{"ok", true}, {"message", "the pressure has recovered at A"}}},
            {"warnings", json::array({"w" + std::to_string(static_cast<int>(value))})}}}};
}

std::vector<json> cycles_of(std::initializer_list<double> values) {
  std::vector<json> cycles;
  for (double v : values) cycles.push_back(cycle_indices(v, 0.8 * static_cast<double>(cycles.size())));
  return cycles;
}

}  // namespace

// Every compared quantity moves by the same relative amount, so the change is known exactly.
TEST(CyclePeriod, ASettledResponseHasPeriodOne) {
  const CyclePeriod p = assess_period(cycles_of({50, 52, 51, 51.02}), 0.01);
  EXPECT_EQ(p.cycles, 1);
  EXPECT_NEAR(p.change_one_apart, 0.02 / 51.02, 1e-12);
  EXPECT_NEAR(p.change_two_apart, std::max(0.98 / 52, 1.0 / 51), 1e-12);
}

// The default study's 20 deg case (docs/performance.md): forward volume 6.45 / 5.06 / 6.34 / 5.04.
TEST(CyclePeriod, AnAlternatingResponseHasPeriodTwo) {
  const CyclePeriod settled = assess_period(cycles_of({6.40, 5.05, 6.41, 5.05}), 0.01);
  EXPECT_EQ(settled.cycles, 2);
  EXPECT_NEAR(settled.change_one_apart, 1.36 / 6.41, 1e-12);
  EXPECT_NEAR(settled.change_two_apart, 0.01 / 6.41, 1e-12);
  // Still settling: cycle k agrees with k - 2 (5.06 / 5.04), k - 1 not with k - 3 (6.45 / 6.34).
  const CyclePeriod settling = assess_period(cycles_of({6.45, 5.06, 6.34, 5.04}), 0.01);
  EXPECT_EQ(settling.cycles, 0);
  EXPECT_NEAR(settling.change_two_apart, 0.11 / 6.45, 1e-12);
  // A tolerance that both pairs meet.
  EXPECT_EQ(assess_period(cycles_of({6.45, 5.06, 6.34, 5.04}), 0.02).cycles, 2);
}

// Period 1 wins when both hold; fewer than four cycles cannot show period 2.
TEST(CyclePeriod, NeedsFourCyclesForPeriodTwoAndPrefersPeriodOne) {
  EXPECT_EQ(assess_period(cycles_of({7, 7, 7, 7}), 0.01).cycles, 1);
  const CyclePeriod three = assess_period(cycles_of({6.4, 5.0, 6.4}), 0.01);
  EXPECT_EQ(three.cycles, 0);
  EXPECT_TRUE(std::isnan(three.change_two_apart));
  EXPECT_TRUE(std::isnan(assess_period(cycles_of({6.4}), 0.01).change_one_apart));
  EXPECT_EQ(assess_period({}, 0.01).cycles, 0);
}

// A cycle whose compared quantities are all null (NaN) agrees with nothing.
TEST(CyclePeriod, ACycleWithoutNumbersIsNotPeriodic) {
  std::vector<json> cycles = cycles_of({6.4, 5.0, 6.4, 5.0});
  for (auto& [key, entry] : cycles[0]["quantities"].items()) entry["value"] = nullptr;
  const CyclePeriod p = assess_period(cycles, 0.01);
  EXPECT_EQ(p.cycles, 0) << "(k - 3, k - 1) cannot be compared";
}

TEST(CyclePeriod, TheIndicesOverTwoCyclesAreTheirMeans) {
  json previous = cycle_indices(6.0, 3.2), last = cycle_indices(4.0, 4.0);
  previous["quantities"]["dvi"]["value"] = nullptr;
  previous["quality"]["aorta_plateau"] = {{"ok", false}, {"message", "A sits before the plateau"}};
  const json mean = mean_over_cycles(std::vector<json>{previous, last});
  const json& el = mean["quantities"]["el_true"];
  EXPECT_DOUBLE_EQ(el["value"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(el["clinical"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(el["minus"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(el["plus"].get<double>(), 6.0);
  EXPECT_EQ(el["cycles"], json::array({6.0, 4.0}));
  EXPECT_TRUE(mean["quantities"]["dvi"]["value"].is_null()) << "a mean with a null is null";
  EXPECT_TRUE(mean["quantities"]["dvi"]["minus"].is_null());
  EXPECT_DOUBLE_EQ(mean["dimensionless"]["eoa_true_jet_over_av"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(mean["energy_cycle"]["viscous"].get<double>(), 50.0);
  EXPECT_EQ(mean["severity"], severity_of(mean["quantities"], 2.0));
  EXPECT_EQ(mean["severity"]["dvi"]["class"], "n/a") << "reclassified from the mean";
  EXPECT_DOUBLE_EQ(mean["last_cycle"]["begin"].get<double>(), 3.2);
  EXPECT_DOUBLE_EQ(mean["last_cycle"]["end"].get<double>(), 4.8);
  EXPECT_DOUBLE_EQ(mean["quality"]["leakage_max"].get<double>(), 6.0) << "the worse of the two";
  EXPECT_FALSE(mean["quality"]["aorta_plateau"]["ok"].get<bool>());
  EXPECT_EQ(mean["quality"]["warnings"], json::array({"the cycle ending at t = 4 s: w6", "w4"}));
}

// Over three cycles (time.average_cycles 3): the means of three, every cycle's value listed.
TEST(CyclePeriod, TheIndicesOverThreeCyclesAreTheirMeans) {
  const std::vector<json> cycles = cycles_of({3.0, 6.0, 9.0});
  const json mean = mean_over_cycles(cycles);
  EXPECT_DOUBLE_EQ(mean["quantities"]["forward_volume"]["value"].get<double>(), 6.0);
  EXPECT_EQ(mean["quantities"]["forward_volume"]["cycles"], json::array({3.0, 6.0, 9.0}));
  EXPECT_DOUBLE_EQ(mean["energy_cycle"]["viscous"].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(mean["last_cycle"]["begin"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(mean["quality"]["leakage_max"].get<double>(), 9.0);
  EXPECT_EQ(mean["quality"]["warnings"].size(), 3u);
  EXPECT_THROW(mean_over_cycles(std::span(cycles).first(1)), std::invalid_argument);
}
