// study/agreement: the factors of a sweep are found from its resolved cases, and each index's
// agreement with el_true is computed over the sweep and within each slice. Exact: the values are
// constructed so that every statistic is a small rational.
#include <gtest/gtest.h>

#include <stdexcept>

#include "study/agreement.hpp"
#include "study/findings.hpp"

namespace {

using nlohmann::json;

json sweep_protocol() {
  return {{"sweep",
           {{"parameters", {{"valve.block_deg", {10, 20, 45}}, {"inlet.p0", {400, 500}}}}, {"grade", "valve.block_deg"}}},
          {"checks",
           {{{"quantity", "tpg_net_mean"}, {"expected", "increasing"}},
            {{"quantity", "eoa_doppler"}, {"expected", "decreasing"}},
            {{"quantity", "el_true"}, {"expected", "increasing"}}}}};
}

// Truth grade * p0 / 100; tpg equal to it except that the two cases of grade 2 at p0 = 400 and
// grade 1 at p0 = 500 (truth 8 and 5) are swapped; eoa = 1 / truth (perfect, decreasing).
// The message of the ProtocolError that parsing `p` must throw ("" and a failure when it parses).
std::string protocol_error(const json& p, const std::string& what_was_accepted) {
  try {
    study::parse_protocol(p, "sweep");
  } catch (const study::ProtocolError& e) {
    return e.what();
  }
  ADD_FAILURE() << what_was_accepted << " was accepted";
  return "";
}

std::vector<study::CaseValues> values_of(const study::Protocol& p) {
  std::vector<study::CaseValues> v;
  for (const auto& c : p.cases) {
    const double el = *c.grade * c.config.inlet.p0 / 100.0;
    v.push_back({c.name, c.grade, true, {{"el_true", el}, {"tpg_net_mean", el}, {"eoa_doppler", 1.0 / el}}});
  }
  return v;
}

const json& find_index(const json& agreement, const std::string& q) {
  for (const json& e : agreement.at("indices"))
    if (e.at("quantity") == q) return e;
  throw std::runtime_error("no index " + q);
}

}  // namespace

TEST(Agreement, FactorsAreTheKeysThatDifferBetweenCases) {
  const study::Protocol p = study::parse_protocol(sweep_protocol(), "sweep");
  ASSERT_EQ(p.cases.size(), 6u);
  std::vector<const study::CaseSpec*> specs;
  for (const auto& c : p.cases) specs.push_back(&c);
  const auto factors = study::find_factors(specs, p.source);
  ASSERT_EQ(factors.size(), 2u);
  EXPECT_EQ(factors[0].path, "inlet.p0");  // key order
  EXPECT_EQ(factors[0].values, (std::vector<json>{400.0, 500.0}));
  EXPECT_EQ(factors[1].path, "valve.block_deg");
  EXPECT_EQ(factors[1].values.size(), 3u);
}

TEST(Agreement, PerfectIndicesAgreeAndASwapIsOneListedDiscordantPair) {
  const study::Protocol p = study::parse_protocol(sweep_protocol(), "sweep");
  std::vector<study::CaseValues> v = values_of(p);
  // Grades 1..3 x p0 400, 500 -> truth 4, 5, 8, 10, 12, 15; swap the index of truths 5 and 8.
  auto with_truth = [&](double el) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].quantities["el_true"] == el) return i;
    throw std::runtime_error("no case");
  };
  const std::size_t i5 = with_truth(5.0), i8 = with_truth(8.0);
  std::swap(v[i5].quantities["tpg_net_mean"], v[i8].quantities["tpg_net_mean"]);
  const json a = study::agreement_json(p, v);
  EXPECT_EQ(a.at("indices").size(), 2u);  // el_true itself is the truth, not an index

  const json& eoa = find_index(a, "eoa_doppler").at("overall");
  EXPECT_EQ(eoa.at("n"), 6);
  EXPECT_DOUBLE_EQ(eoa.at("spearman").get<double>(), -1.0);
  EXPECT_EQ(eoa.at("discordant"), 0);

  const json& tpg = find_index(a, "tpg_net_mean");
  const json& all = tpg.at("overall");
  EXPECT_EQ(all.at("pairs"), 15);
  EXPECT_EQ(all.at("discordant"), 1);
  EXPECT_NEAR(all.at("discordant_fraction").get<double>(), 1.0 / 15.0, 1e-15);
  EXPECT_NEAR(all.at("kendall").get<double>(), 13.0 / 15.0, 1e-15);
  ASSERT_EQ(all.at("discordant_pairs").size(), 1u);
  const json names = all.at("discordant_pairs")[0].at("cases");
  EXPECT_TRUE(names == (json{v[i5].name, v[i8].name}) || names == (json{v[i8].name, v[i5].name})) << names;
  // Slices: p0 = 400 (3 cases), p0 = 500, then the three grades (2 cases each).
  const json& slices = tpg.at("slices");
  ASSERT_EQ(slices.size(), 5u);
  EXPECT_EQ(slices[0].at("factor"), "inlet.p0");
  EXPECT_EQ(slices[0].at("n"), 3);
  // Within p0 = 400 (truth 4, 8, 12; tpg 4, 5, 12) and p0 = 500 (truth 5, 10, 15; tpg 8, 10, 15):
  // the swap moves values across slices, but within each the order still holds.
  EXPECT_EQ(slices[0].at("discordant"), 0);
  EXPECT_EQ(slices[1].at("discordant"), 0);
  EXPECT_TRUE(slices[2].at("spearman").is_null());  // two cases: no correlation
}

TEST(Agreement, ASweepOverGradeAndFlowRanksTheGradesWithinEachSlice) {
  const study::Protocol p = study::parse_protocol(sweep_protocol(), "sweep");
  ASSERT_EQ(p.checks.size(), 6u);  // 3 checks x 2 values of inlet.p0
  EXPECT_EQ(p.checks[0].slice, "inlet.p0 = 400.0");
  EXPECT_EQ(p.checks[1].slice, "inlet.p0 = 500.0");
  EXPECT_EQ(p.checks[0].cases.size(), 3u);
  std::vector<study::CaseValues> v = values_of(p);
  const study::RankingResult r = study::evaluate_ranking(p.checks[0], v);
  EXPECT_TRUE(r.monotone);
  EXPECT_EQ(r.grades, (std::vector<double>{1, 2, 3}));
}

namespace {

// Grades 1, 2 x aorta 0.9, 1.6 x stroke volume 5, 10, flow-driven. Synthetic indices that show
// each clinical effect: the recovery 10 / aorta grows as the aorta narrows; the Gorlin area
// grows with the flow, the true jet area does not; the truth grade * sv / aorta depends on the
// aorta that the Doppler area (1 / grade) ignores and ELCo (aorta / grade) sees.
study::Protocol clinical_sweep() {
  return study::parse_protocol(
      {{"base", {{"inlet", {{"kind", "ejection_flow"}, {"t4", 0.8}}}, {"time", {{"cycles", 1}}}}},
       {"sweep",
        {{"parameters",
          {{"valve.block_deg", {10, 30}}, {"geometry.aorta_height", {0.9, 1.6}}, {"inlet.stroke_volume", {5, 10}}}},
         {"grade", "valve.block_deg"}}},
       {"checks", {{{"quantity", "eoa_doppler"}, {"expected", "decreasing"}}}}},
      "clinical");
}

std::vector<study::CaseValues> clinical_values(const study::Protocol& p) {
  std::vector<study::CaseValues> v;
  for (const auto& c : p.cases) {
    const double g = *c.grade, a = c.config.geometry.aorta_height, sv = c.config.inlet.stroke_volume;
    v.push_back({c.name, c.grade, true,
                 {{"el_true", g * sv / a},
                  {"tpg_net_mean", 100.0},
                  {"tpg_doppler_mean", 100.0 + 10.0 / a},
                  {"eoa_gorlin_net", (1.0 + 0.1 * sv) / g},
                  {"eoa_true_jet", 1.0 / g},
                  {"eoa_doppler", 1.0 / g},
                  {"elco", a / g}}});
  }
  return v;
}

}  // namespace

TEST(Findings, TheClinicalEffectsAreFoundWhereTheSweepShowsThem) {
  const study::Protocol p = clinical_sweep();
  ASSERT_EQ(p.cases.size(), 8u);
  const json f = study::findings_json(p, clinical_values(p));
  const json& recovery = f.at("pressure_recovery");
  EXPECT_EQ(recovery.at("groups_checked"), 4);  // 2 grades x 2 flows, each along 2 aorta sizes
  EXPECT_EQ(recovery.at("groups_holding"), 4);
  EXPECT_TRUE(recovery.at("holds").get<bool>());
  const json& gorlin = f.at("gorlin_flow");
  EXPECT_EQ(gorlin.at("groups_checked"), 4);
  EXPECT_EQ(gorlin.at("groups_gorlin_increasing_with_flow"), 4);
  // Gorlin (1.5, 2) / g: spread 0.5 / 1.75; the true jet area does not move.
  EXPECT_NEAR(gorlin.at("median_gorlin_spread").get<double>(), 0.5 / 1.75, 1e-12);
  EXPECT_NEAR(gorlin.at("median_true_jet_spread").get<double>(), 0.0, 1e-15);
  const json& elco = f.at("elco_aorta");
  EXPECT_TRUE(elco.at("holds").get<bool>()) << elco.dump();
  EXPECT_LT(elco.at("kendall_elco").get<double>(), elco.at("kendall_eoa_doppler").get<double>());
}

TEST(Findings, NotApplicableWithoutTheFactorTheyNeed) {
  const json f = study::findings_json(study::parse_protocol(sweep_protocol(), "sweep"), {});
  for (const char* k : {"pressure_recovery", "gorlin_flow", "elco_aorta"}) {
    EXPECT_FALSE(f.at(k).at("applicable").get<bool>()) << k;
    EXPECT_NE(f.at(k).at("reason").get<std::string>().find("is not varied"), std::string::npos) << k;
  }
}

TEST(ErrorBars, EveryCaseGetsACompanionOnACoarserMeshThatIsNeverRanked) {
  json p = sweep_protocol();
  p["base"]["mesh"]["h"] = 0.05;
  p["base"]["uncertainty"] = {{"mesh_ratio", 2.0}};
  const study::Protocol r = study::parse_protocol(p, "sweep");
  ASSERT_EQ(r.cases.size(), 12u);  // 6 cases and their companions
  EXPECT_EQ(r.cases[1].name, r.cases[0].name + "-coarse");
  EXPECT_EQ(r.cases[1].companion_of, r.cases[0].name);
  EXPECT_DOUBLE_EQ(r.cases[1].config.mesh.h, 0.1);
  EXPECT_DOUBLE_EQ(r.cases[1].config.uncertainty.mesh_ratio, 1.0);
  EXPECT_FALSE(r.cases[1].grade.has_value());
  EXPECT_EQ(r.checks.size(), 6u);  // the companions change no ranking
  for (const auto& c : r.checks) EXPECT_EQ(c.cases.size(), 3u);
  // A coarse mesh out of range is reported at the key that asked for it.
  p["base"]["mesh"]["h"] = 0.1;
  p["base"]["uncertainty"]["mesh_ratio"] = 4.0;
  const std::string coarse = protocol_error(p, "a coarse mesh.h = 0.4");
  EXPECT_NE(coarse.find("base.uncertainty.mesh_ratio = 4.0: makes the companion run"), std::string::npos) << coarse;
  EXPECT_NE(coarse.find("use mesh.h = 0.4 (0.1 x mesh_ratio 4), where mesh.h must lie in (0, 0.25]"), std::string::npos)
      << coarse;
  // A rule elsewhere that the case's mesh meets and the companion's does not names the companion's mesh.
  p["base"]["mesh"]["h"] = 1.0 / 32;
  p["base"]["uncertainty"]["mesh_ratio"] = 2.0;
  p["base"]["valve"]["length"] = 0.1;  // at least two cells: 0.0625 on the case's mesh, 0.125 on the companion's
  const std::string short_leaflet = protocol_error(p, "a leaflet of 0.1 cm on the companion's mesh");
  EXPECT_NE(short_leaflet.find("base.valve.length = 0.1: must be at least two mesh cells at the hinge"), std::string::npos)
      << short_leaflet;
  EXPECT_NE(short_leaflet.find("-coarse\", on mesh.h = 0.0625 = 0.03125 x mesh_ratio 2: refine the case's mesh or lower "
                               "uncertainty.mesh_ratio)"),
            std::string::npos)
      << short_leaflet;
  EXPECT_EQ(short_leaflet.find("(case \""), std::string::npos) << short_leaflet;  // said once, not twice
}

TEST(ErrorBars, ALadderOfThreeLevelsAddsACompanionAtTheSquaredRatio) {
  json p = sweep_protocol();
  p["base"]["mesh"]["h"] = 0.04;
  p["base"]["uncertainty"] = {{"mesh_ratio", 1.5}, {"levels", 3}};
  const study::Protocol r = study::parse_protocol(p, "sweep");
  ASSERT_EQ(r.cases.size(), 18u);  // 6 cases and two companions each
  EXPECT_EQ(r.cases[1].name, r.cases[0].name + "-coarse");
  EXPECT_EQ(r.cases[2].name, r.cases[0].name + "-coarser");
  EXPECT_EQ(r.cases[1].companion_level, 1);
  EXPECT_EQ(r.cases[2].companion_level, 2);
  EXPECT_EQ(r.cases[2].companion_of, r.cases[0].name);
  EXPECT_DOUBLE_EQ(r.cases[1].config.mesh.h, 0.06);
  EXPECT_DOUBLE_EQ(r.cases[2].config.mesh.h, 0.09);
  EXPECT_EQ(r.cases[2].config.uncertainty.levels, 2);  // a companion has no companions
  EXPECT_EQ(r.checks.size(), 6u);
  for (const auto& c : r.checks) EXPECT_EQ(c.cases.size(), 3u);
  // The coarsest mesh out of range is reported at the key that asked for it.
  p["base"]["uncertainty"]["mesh_ratio"] = 3.0;
  const std::string coarsest = protocol_error(p, "a coarsest mesh.h = 0.36");
  EXPECT_NE(coarsest.find("base.uncertainty.levels = 3: makes the companion run"), std::string::npos) << coarsest;
  EXPECT_NE(coarsest.find("-coarser\" use mesh.h = 0.36 (0.04 x mesh_ratio 3^2), where mesh.h must lie in (0, 0.25]"),
            std::string::npos)
      << coarsest;
  // Three levels without a coarser mesh, and four levels, are refused at the key.
  for (const json& bad : {json{{"mesh_ratio", 1.0}, {"levels", 3}}, json{{"mesh_ratio", 2.0}, {"levels", 4}}}) {
    p["base"]["uncertainty"] = bad;
    const std::string refused = protocol_error(p, bad.dump());
    EXPECT_NE(refused.find("base.uncertainty.levels"), std::string::npos) << refused;
  }
  // A case named like another's companion collides with it.
  p["base"]["uncertainty"] = {{"mesh_ratio", 1.5}, {"levels", 3}};
  const std::string first = r.cases[0].name;
  p["cases"] = json::array({json{{"name", first}}, json{{"name", first + "-coarser"}}});
  p.erase("sweep");
  const std::string collision = protocol_error(p, "a case named " + first + "-coarser");
  EXPECT_NE(collision.find("collides with the companion run"), std::string::npos) << collision;
}

TEST(ErrorBars, AStepSmallerThanTheCombinedErrorBarsIsWithinUncertaintyNotBroken) {
  const study::Protocol p = study::parse_protocol(sweep_protocol(), "sweep");
  std::vector<study::CaseValues> v = values_of(p);
  const study::RankingCheck& check = p.checks[0];  // tpg_net_mean increasing, p0 = 400: truth 4, 8, 12
  auto at = [&](std::size_t k) -> study::CaseValues& {
    for (auto& c : v)
      if (c.name == check.cases[k]) return c;
    throw std::runtime_error("no case");
  };
  at(1).quantities["tpg_net_mean"] = 3.5;  // 4 -> 3.5: a reversal of 0.5
  EXPECT_FALSE(study::evaluate_ranking(check, v).monotone);
  at(0).uncertainty["tpg_net_mean"] = 0.3;
  at(1).uncertainty["tpg_net_mean"] = 0.3;  // bars 0.6 > 0.5
  const study::RankingResult r = study::evaluate_ranking(check, v);
  EXPECT_TRUE(r.monotone);
  EXPECT_TRUE(r.broken.empty());
  ASSERT_EQ(r.within_uncertainty.size(), 1u);
  EXPECT_NE(r.within_uncertainty[0].find("within the error bars"), std::string::npos);
}
