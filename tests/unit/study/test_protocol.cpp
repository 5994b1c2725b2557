// The protocol reader: the shipped protocols, merge and sweep rules, and every validation error
// with the JSON path it must name (docs/protocols.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "study/protocol.hpp"
#include "study/to_engine.hpp"
#include "study/config_rules.hpp"
#include "engine/mesh/structured_mesher.hpp"

namespace {

using nlohmann::json;
using study::ProtocolError;

const std::filesystem::path kProtocols = std::filesystem::path(AVS_TEST_DATA_DIR) / ".." / ".." / "protocols";

// The error message of parse_protocol (empty when it does not throw).
std::string error_of(const json& protocol, const std::string& default_name = "t") {
  try {
    study::parse_protocol(protocol, default_name);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return {};
}

#define EXPECT_ERROR(protocol, text)                                                  \
  do {                                                                                \
    const std::string message_ = error_of(protocol);                                  \
    EXPECT_NE(message_.find(text), std::string::npos) << "message: \"" << message_    \
                                                      << "\"\nexpected to contain: " << (text); \
  } while (0)

// Two graded cases over a given base.
json two_cases(json base = json::object()) {
  return {{"base", base}, {"cases", {{{"name", "a"}, {"grade", 1}}, {{"name", "b"}, {"grade", 2}}}}};
}

// One case with the given sections.
json one_case(json sections) {
  sections["name"] = "c";
  return {{"cases", json::array({sections})}};
}

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

std::vector<std::string> names_of(const study::Protocol& p) {
  std::vector<std::string> names;
  for (const auto& c : p.cases) names.push_back(c.name);
  return names;
}

const std::vector<std::string> kIncreasing = {"el_true",          "dissipation_cycle",   "tpg_catheter_mean",
                                              "tpg_net_mean",     "tpg_doppler_mean",    "tpg_simplified_mean",
                                              "el_garcia",        "el_garcia_true_jet",  "v_vc_peak"};
const std::vector<std::string> kDecreasing = {"eoa_doppler", "eoa_gorlin_vc", "eoa_gorlin_net", "eoa_true_jet",
                                              "elco"};

// ci_quick leaves out v_vc_peak (it saturates at the coarse mesh's first cycle) and ranks the
// true jet EOA with a 0.5 % tie tolerance.
void expect_stenosis_checks(const study::Protocol& p, bool ci = false) {
  std::vector<std::string> increasing(kIncreasing.begin(), kIncreasing.end());
  if (ci) std::erase(increasing, std::string("v_vc_peak"));
  ASSERT_EQ(p.checks.size(), increasing.size() + kDecreasing.size());
  for (std::size_t i = 0; i < p.checks.size(); ++i) {
    const auto& c = p.checks[i];
    const bool up = i < increasing.size();
    EXPECT_EQ(c.quantity, up ? increasing[i] : kDecreasing[i - increasing.size()]);
    EXPECT_EQ(c.expected, up ? study::Direction::increasing : study::Direction::decreasing) << c.quantity;
    EXPECT_EQ(c.cases, (std::vector<std::string>{"block10", "block20", "block45"})) << c.quantity;
    EXPECT_DOUBLE_EQ(c.tie_tolerance, ci && c.quantity == "eoa_true_jet" ? 0.005 : 0.01) << c.quantity;
  }
}

// ---- shipped protocols -------------------------------------------------------------------------

TEST(ShippedProtocol, StenosisGrades) {
  const auto p = study::read_protocol(kProtocols / "stenosis_grades.json");
  EXPECT_EQ(p.name, "stenosis_grades");
  EXPECT_FALSE(p.description.empty());
  ASSERT_EQ(names_of(p), (std::vector<std::string>{"block10", "block20", "block45", "sinus_block45"}));
  const double blocks[] = {10, 20, 45, 45};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& c = p.cases[i].config;
    EXPECT_DOUBLE_EQ(c.valve.block_deg, blocks[i]);
    EXPECT_EQ(c.valve.mode, study::ValveMode::free);
    EXPECT_EQ(c.inlet.kind, study::InletKind::paper_pulse);
    EXPECT_EQ(c.time.mode, study::TimeMode::transient);
    EXPECT_EQ(c.time.cycles, 8);  // the most: cycles until periodic within 2 %, the mean of the last two
    EXPECT_DOUBLE_EQ(c.time.periodicity, 0.02);
    EXPECT_EQ(c.time.average_cycles, 2);
    EXPECT_DOUBLE_EQ(c.time.dt, 2e-3);  // within 1.3 % of dt = 1e-3 (docs/performance.md)
    EXPECT_DOUBLE_EQ(c.time.t_end, 6.4);
    EXPECT_DOUBLE_EQ(c.mesh.h, 1.0 / 32.0);
    // Peak opening, closed valve and end of every cycle from the third (a case may stop there),
    // and the paper's Fig. 6
    EXPECT_EQ(c.output.snapshot_times.front(), 1.85);
    EXPECT_NE(std::find(c.output.snapshot_times.begin(), c.output.snapshot_times.end(), 2.67),
              c.output.snapshot_times.end());
    EXPECT_EQ(c.output.snapshot_times.back(), 6.4);
    EXPECT_DOUBLE_EQ(c.valve.hinge_y, 1.0);  // the sinus starts at the hinge: wall height 1 there
    EXPECT_EQ(c.geometry.sinus, i == 3);
  }
  EXPECT_EQ(p.cases[0].grade, 1.0);
  EXPECT_EQ(p.cases[1].grade, 2.0);
  EXPECT_EQ(p.cases[2].grade, 3.0);
  EXPECT_FALSE(p.cases[3].grade.has_value());
  expect_stenosis_checks(p);
}

TEST(ShippedProtocol, CiQuick) {
  const auto p = study::read_protocol(kProtocols / "ci_quick.json");
  EXPECT_EQ(p.name, "ci_quick");
  ASSERT_EQ(names_of(p), (std::vector<std::string>{"block10", "block20", "block45"}));
  for (const auto& c : p.cases) {
    EXPECT_DOUBLE_EQ(c.config.mesh.h, 1.0 / 16.0);
    EXPECT_EQ(c.config.time.cycles, 1);
    EXPECT_DOUBLE_EQ(c.config.time.t_end, 0.8);
    EXPECT_EQ(c.config.output.checkpoint_every, 200);
    // default snapshots: peak opening, closed valve, end of the last cycle [0, 0.8]
    ASSERT_EQ(c.config.output.snapshot_times.size(), 3u);
    EXPECT_NEAR(c.config.output.snapshot_times[0], 0.25, 1e-12);
    EXPECT_NEAR(c.config.output.snapshot_times[1], 0.65, 1e-12);
    EXPECT_DOUBLE_EQ(c.config.output.snapshot_times[2], 0.8);
  }
  EXPECT_EQ(p.cases[2].grade, 3.0);
  expect_stenosis_checks(p, true);
}

TEST(ShippedProtocol, FixedLeafletStokes) {
  const auto p = study::read_protocol(kProtocols / "fixed_leaflet_stokes.json");
  ASSERT_EQ(names_of(p), (std::vector<std::string>{"stokes_fixed_deg_10", "stokes_fixed_deg_20", "stokes_fixed_deg_45",
                                                   "stokes_fixed_deg_90"}));
  const double angles[] = {10, 20, 45, 90};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& c = p.cases[i];
    EXPECT_EQ(c.grade, static_cast<double>(i + 1));
    EXPECT_DOUBLE_EQ(c.config.valve.fixed_deg, angles[i]);
    EXPECT_EQ(c.config.valve.mode, study::ValveMode::fixed);
    EXPECT_EQ(c.config.time.mode, study::TimeMode::steady);
    EXPECT_FALSE(c.config.fluid.convection);
    EXPECT_EQ(c.config.inlet.kind, study::InletKind::constant);
    EXPECT_DOUBLE_EQ(c.config.inlet.pressure, 500.0);
    EXPECT_DOUBLE_EQ(c.config.time.t_end, 0.0);
    EXPECT_EQ(c.config.output.snapshot_times, std::vector<double>{0.0});  // the steady state
    EXPECT_DOUBLE_EQ(c.config.mesh.h, 1.0 / 32.0);
  }
  ASSERT_EQ(p.checks.size(), 2u);
  EXPECT_EQ(p.checks[0].quantity, "el_true");
  EXPECT_EQ(p.checks[0].expected, study::Direction::increasing);
  EXPECT_EQ(p.checks[1].quantity, "eoa_true_jet");
  EXPECT_EQ(p.checks[1].expected, study::Direction::decreasing);
  EXPECT_EQ(p.checks[1].cases.size(), 4u);
}

TEST(ShippedProtocol, TheSweepsRankTheGradesWithinEachSliceOfFlowAndAorta) {
  const auto ci = study::read_protocol(kProtocols / "ci_sweep.json");
  EXPECT_EQ(ci.cases.size(), 6u);
  EXPECT_EQ(ci.checks.size(), 11u * 2);  // each check in the two aorta slices
  const auto full = study::read_protocol(kProtocols / "validation_sweep.json");
  ASSERT_EQ(full.cases.size(), 144u);
  EXPECT_EQ(full.checks.size(), 15u * 9);  // 3 flows x 3 aortas
  for (const auto& c : full.checks) EXPECT_EQ(c.cases.size(), 8u) << c.slice;
  EXPECT_EQ(full.cases[1].companion_of, full.cases[0].name);
}

TEST(ShippedProtocol, RoundTripOfEveryCase) {
  int n = 0;
  for (const char* file : {"stenosis_grades.json", "stenosis_grades_h16.json", "stenosis_grades_h64.json", "stenosis_grades_periodic.json", "block20_h64.json", "ci_quick.json",
                           "fixed_leaflet_stokes.json", "ci_sweep.json", "validation_sweep.json",
                           "fixed_leaflet_refined.json", "fixed_leaflet_refined_ladder.json",
                           "pressure_stabilisation_ladder.json", "fixed_leaflet_forms.json",
                           "stenosis_grades_projected.json", "stenosis_grades_projected_dt1e-3.json",
                           "stenosis_grades_h64_projected.json", "stenosis_grades_ladder.json",
                           "stenosis_grades_ladder_projected.json"}) {
    for (const auto& c : study::read_protocol(kProtocols / file).cases) {
      EXPECT_EQ(c.resolved, study::to_json(c.config)) << c.name;
      const auto back = study::config_from_json(c.resolved, "x");
      EXPECT_TRUE(back == c.config) << file << " " << c.name;
      // and through the text form, as a results folder stores it
      EXPECT_TRUE(study::config_from_json(json::parse(c.resolved.dump()), "x") == c.config) << c.name;
      ++n;
    }
  }
  // the validation sweep's 72 cases have their companions; the two ladders' 4 cases two each
  EXPECT_EQ(n, 11 + 4 + 4 + 3 + 1 + 6 + 2 * 72 + 12 + 12 + 18 + 16 + 4 + 4 + 4 + 2 * 3 * 4);
}

// Every protocol shipped in protocols/ reads and round-trips, the listed ones above and any other
// (a new protocol cannot land unread).
TEST(ShippedProtocol, EveryFileReadsAndRoundTrips) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kProtocols)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const auto p = study::read_protocol(entry.path());
    EXPECT_FALSE(p.cases.empty()) << entry.path();
    for (const auto& c : p.cases)
      EXPECT_TRUE(study::config_from_json(json::parse(c.resolved.dump()), "x") == c.config)
          << entry.path() << " " << c.name;
  }
  EXPECT_GE(files, 20);
}

TEST(ShippedProtocol, FixedLeafletPulseAngles) {
  const auto p = study::read_protocol(kProtocols / "fixed_leaflet_pulse_angles.json");
  ASSERT_EQ(p.cases.size(), 6u);
  int references = 0;
  for (const auto& c : p.cases) {
    EXPECT_EQ(c.config.valve.mode, study::ValveMode::fixed);
    EXPECT_TRUE(c.config.valve.fixed_deg == 10 || c.config.valve.fixed_deg == 20) << c.name;
    if (c.config.reference.body_fitted) {
      ++references;
      EXPECT_DOUBLE_EQ(c.config.mesh.h, 1.0 / 32);
      EXPECT_DOUBLE_EQ(c.config.reference.h, 1.0 / 64);
    }
  }
  EXPECT_EQ(references, 2);
}

// ---- resolution, merge, sweep ------------------------------------------------------------------

TEST(Resolve, EveryKeyPresent) {
  const json j = study::to_json(study::default_config());
  const std::pair<const char*, std::size_t> sizes[] = {{"geometry", 9}, {"mesh", 7},     {"fluid", 10},   {"inlet", 12},
                                                       {"valve", 11},   {"coupling", 7}, {"surface", 3}, {"time", 8},
                                                       {"sections", 7}, {"output", 2},   {"limits", 2},
                                                       {"uncertainty", 4}, {"reference", 2}};
  EXPECT_EQ(j.size(), 13u);
  for (const auto& [section, n] : sizes) EXPECT_EQ(j.at(section).size(), n) << section;
  EXPECT_TRUE(j["sections"]["doppler_x"].is_null());
  EXPECT_EQ(j["sections"]["vena_contracta"], "peak_flow_section");  // the paper's: the argmin, held
  EXPECT_EQ(j["sections"]["vena_contracta_tolerance"], 0.0);
  EXPECT_EQ(j["valve"]["mode"], "free");
  EXPECT_EQ(j["coupling"]["scheme"], "geometry_explicit");
  EXPECT_TRUE(j["time"]["cycles"].is_number_integer());
}

TEST(Resolve, DefaultsAndDerivedValues) {
  const auto c = study::config_from_json(json::object(), "x");
  EXPECT_DOUBLE_EQ(c.time.t_end, 4.0);  // 5 cycles x 0.8
  ASSERT_EQ(c.output.snapshot_times.size(), 3u);
  EXPECT_NEAR(c.output.snapshot_times[0], 3.45, 1e-12);
  EXPECT_NEAR(c.output.snapshot_times[1], 3.85, 1e-12);
  EXPECT_DOUBLE_EQ(c.output.snapshot_times[2], 4.0);
  EXPECT_DOUBLE_EQ(c.valve.hinge_y, 1.0);
  EXPECT_DOUBLE_EQ(c.valve.block_deg, 45.0);
  // a different period moves t_end and the snapshots
  const auto d = study::config_from_json({{"inlet", {{"t4", 1.0}}}, {"time", {{"cycles", 3}}}}, "x");
  EXPECT_DOUBLE_EQ(d.time.t_end, 3.0);
  EXPECT_NEAR(d.output.snapshot_times[0], 2.3125, 1e-12);
  EXPECT_NEAR(d.output.snapshot_times[1], 2.8125, 1e-12);
}

TEST(Resolve, HingeOnTheSinusWall) {
  const json config = {{"geometry", {{"sinus", true}, {"sinus_start", 1.5}, {"sinus_length", 1.6}, {"sinus_amplitude", 0.35}}},
                       {"valve", {{"hinge_x", 2.3}}},
                       {"sections", {{"ventricle_x", 1.0}}}};
  const auto c = study::config_from_json(config, "x");
  EXPECT_NEAR(c.valve.hinge_y, 1.35, 1e-12);  // 1 + 0.35 sin^2(pi 0.8 / 1.6)
  const auto g = study::config_from_json({{"geometry", {{"height", 2.0}}}}, "x");
  EXPECT_DOUBLE_EQ(g.valve.hinge_y, 2.0);
}

TEST(Resolve, ConstantInletTransient) {
  const auto c = study::config_from_json({{"inlet", {{"kind", "constant"}}}, {"time", {{"t_end", 2.0}, {"cycles", 9}}}}, "x");
  EXPECT_DOUBLE_EQ(c.time.t_end, 2.0);
  EXPECT_EQ(c.output.snapshot_times, (std::vector<double>{2.0}));
}

TEST(Resolve, PrescribedValve) {
  const json valve = {{"mode", "prescribed"}, {"prescribed_times", {0, 0.3, 0.8}}, {"prescribed_deg", {90, 20, 90}}};
  const auto c = study::config_from_json({{"valve", valve}}, "x");
  EXPECT_EQ(c.valve.mode, study::ValveMode::prescribed);
  EXPECT_EQ(c.valve.prescribed_deg, (std::vector<double>{90, 20, 90}));
}

TEST(Merge, CaseOverridesBaseKeyByKey) {
  json p = {{"base", {{"valve", {{"block_deg", 30}, {"inertia", 1.0}}}, {"sections", {{"doppler_x", 3.0}}},
                      {"output", {{"snapshot_times", {1.0, 2.0}}}}}},
            {"cases",
             {{{"name", "a"}, {"valve", {{"block_deg", 40}}}, {"output", {{"snapshot_times", {3.0}}}}},
              {{"name", "b"}, {"sections", {{"doppler_x", nullptr}}}, {"mesh", {{"h", 0.05}}}}}}};
  const auto r = study::parse_protocol(p, "merge");
  ASSERT_EQ(r.cases.size(), 2u);
  const auto& a = r.cases[0].config;
  const auto& b = r.cases[1].config;
  EXPECT_DOUBLE_EQ(a.valve.block_deg, 40);
  EXPECT_DOUBLE_EQ(a.valve.inertia, 1.0);  // kept from base
  EXPECT_EQ(a.output.snapshot_times, (std::vector<double>{3.0}));  // arrays are replaced whole
  EXPECT_EQ(a.sections.doppler_x, 3.0);
  EXPECT_DOUBLE_EQ(b.valve.block_deg, 30);
  EXPECT_DOUBLE_EQ(b.mesh.h, 0.05);
  EXPECT_FALSE(b.sections.doppler_x.has_value());  // null overrides a number
  EXPECT_EQ(b.output.snapshot_times, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(r.name, "merge");
  EXPECT_EQ(r.source, p);
}

TEST(Merge, NoCasesRunsTheBase) {
  const auto r = study::parse_protocol({{"base", {{"valve", {{"block_deg", 20}}}}}}, "only_base");
  ASSERT_EQ(r.cases.size(), 1u);
  EXPECT_EQ(r.cases[0].name, "only_base");
  EXPECT_FALSE(r.cases[0].grade.has_value());
  EXPECT_DOUBLE_EQ(r.cases[0].config.valve.block_deg, 20);
  EXPECT_TRUE(r.checks.empty());
  EXPECT_EQ(study::parse_protocol({{"name", "named"}}, "stem").cases[0].name, "named");
}

TEST(Sweep, CartesianProductOfTheBase) {
  const json p = {{"name", "s"},
                  {"sweep",
                   {{"parameters", {{"valve.block_deg", {45, 20, 10}}, {"mesh.h", {0.0625, 0.03125}}}},
                    {"grade", "valve.block_deg"}}}};
  const auto r = study::parse_protocol(p, "x");
  // keys in JSON object order (sorted): mesh.h varies slowest
  EXPECT_EQ(names_of(r), (std::vector<std::string>{"s_h_0.0625_block_deg_45", "s_h_0.0625_block_deg_20",
                                                   "s_h_0.0625_block_deg_10", "s_h_0.03125_block_deg_45",
                                                   "s_h_0.03125_block_deg_20", "s_h_0.03125_block_deg_10"}));
  const double grades[] = {1, 2, 3, 1, 2, 3};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(r.cases[i].grade, grades[i]);
  EXPECT_DOUBLE_EQ(r.cases[4].config.mesh.h, 0.03125);
  EXPECT_DOUBLE_EQ(r.cases[4].config.valve.block_deg, 20);
}

TEST(Sweep, MultipliesEveryCaseAndPrintsValues) {
  const json p = {{"cases", {{{"name", "a"}}, {{"name", "b"}, {"valve", {{"length", 0.5}}}}}},
                  {"sweep", {{"parameters", {{"inlet.outlet_pressure", {-100, 2.5}}}}}}};
  const auto r = study::parse_protocol(p, "x");
  EXPECT_EQ(names_of(r), (std::vector<std::string>{"a_outlet_pressure_-100", "a_outlet_pressure_2.5",
                                                   "b_outlet_pressure_-100", "b_outlet_pressure_2.5"}));
  EXPECT_DOUBLE_EQ(r.cases[3].config.valve.length, 0.5);
  EXPECT_DOUBLE_EQ(r.cases[3].config.inlet.outlet_pressure, 2.5);
  EXPECT_FALSE(r.cases[0].grade.has_value());
}

TEST(Sweep, WithoutNameUsesTheProtocolName) {
  const auto r = study::parse_protocol({{"sweep", {{"parameters", {{"geometry.sinus", {false, true}}}}}}}, "proto");
  EXPECT_EQ(names_of(r), (std::vector<std::string>{"proto_sinus_false", "proto_sinus_true"}));
  EXPECT_TRUE(r.cases[1].config.geometry.sinus);
}

TEST(Sweep, SweptValueOverridesTheCase) {
  const json p = {{"cases", {{{"name", "a"}, {"valve", {{"block_deg", 30}, {"inertia", 2.0}}}}}},
                  {"sweep", {{"parameters", {{"valve.block_deg", {10, 20}}}}, {"grade", "valve.block_deg"}}}};
  const auto r = study::parse_protocol(p, "x");
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_DOUBLE_EQ(r.cases[0].config.valve.block_deg, 10);
  EXPECT_DOUBLE_EQ(r.cases[1].config.valve.block_deg, 20);
  EXPECT_DOUBLE_EQ(r.cases[1].config.valve.inertia, 2.0);
  EXPECT_EQ(r.cases[1].grade, 2.0);
}

// The example of docs/protocols.md, with the result the text states.
TEST(Docs, Example) {
  const json p = json::parse(R"({
    "schema_version": 1,
    "name": "two_grades",
    "description": "Two stops, coarse mesh",
    "base": {"mesh": {"h": 0.0625}, "time": {"cycles": 2}, "valve": {"mode": "free"}},
    "cases": [
      {"name": "mild", "grade": 1, "valve": {"block_deg": 10}},
      {"name": "severe", "grade": 2, "valve": {"block_deg": 45}},
      {"name": "severe_sinus", "valve": {"block_deg": 45}, "geometry": {"sinus": true}}
    ],
    "checks": [
      {"quantity": "el_true", "expected": "increasing"},
      {"quantity": "eoa_doppler", "expected": "decreasing", "tie_tolerance": 0.02}
    ]
  })");
  const auto r = study::parse_protocol(p, "ignored");
  EXPECT_EQ(r.name, "two_grades");
  EXPECT_EQ(r.description, "Two stops, coarse mesh");
  ASSERT_EQ(r.cases.size(), 3u);
  for (const auto& c : r.cases) {
    EXPECT_DOUBLE_EQ(c.config.time.t_end, 1.6);
    ASSERT_EQ(c.config.output.snapshot_times.size(), 3u);
    EXPECT_NEAR(c.config.output.snapshot_times[0], 1.05, 1e-12);
    EXPECT_NEAR(c.config.output.snapshot_times[1], 1.45, 1e-12);
  }
  ASSERT_EQ(r.checks.size(), 2u);
  for (const auto& c : r.checks) EXPECT_EQ(c.cases, (std::vector<std::string>{"mild", "severe"}));
  EXPECT_DOUBLE_EQ(r.checks[1].tie_tolerance, 0.02);
}

TEST(Checks, DefaultsToGradedCasesAndReadsTolerance) {
  json p = two_cases();
  p["cases"].push_back({{"name", "ungraded"}});
  p["checks"] = {{{"quantity", "el_true"}, {"expected", "increasing"}},
                 {{"quantity", "elco"}, {"expected", "decreasing"}, {"cases", {"b", "a"}}, {"tie_tolerance", 0.05}}};
  const auto r = study::parse_protocol(p, "x");
  ASSERT_EQ(r.checks.size(), 2u);
  EXPECT_EQ(r.checks[0].cases, (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(r.checks[0].tie_tolerance, 0.01);
  EXPECT_EQ(r.checks[1].cases, (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(r.checks[1].expected, study::Direction::decreasing);
  EXPECT_DOUBLE_EQ(r.checks[1].tie_tolerance, 0.05);
}

// ---- errors: the examples of the brief ---------------------------------------------------------

TEST(ProtocolErrors, RangeOfACaseValue) {
  json p = two_cases();
  p["cases"].push_back({{"name", "c"}, {"valve", {{"block_deg", 95}}}});
  EXPECT_ERROR(p, "cases[2].valve.block_deg = 95: must lie in (0, 90)");
  try {
    study::parse_protocol(p, "x");
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.path(), "cases[2].valve.block_deg");
    EXPECT_EQ(e.value(), json(95));
    EXPECT_EQ(e.file(), "");
  }
}

TEST(ProtocolErrors, WrongType) {
  EXPECT_ERROR(two_cases({{"mesh", {{"h", "fine"}}}}), "base.mesh.h = \"fine\": must be a number");
  EXPECT_ERROR(two_cases({{"fluid", {{"supg", "yes"}}}}), "base.fluid.supg = \"yes\": must be true or false");
  EXPECT_ERROR(two_cases({{"valve", {{"mode", "fre"}}}}), "base.valve.mode = \"fre\": must be one of \"none\", \"free\"");
  EXPECT_ERROR(two_cases({{"valve", {{"mode", "fre"}}}}), "(did you mean \"free\"?)");
  EXPECT_ERROR(two_cases({{"sections", {{"doppler_x", "vc"}}}}), "base.sections.doppler_x = \"vc\": must be a number or null");
  EXPECT_ERROR(two_cases({{"output", {{"snapshot_times", {1.0, "x"}}}}}), "base.output.snapshot_times[1] = \"x\": must be a number");
  EXPECT_ERROR(two_cases({{"mesh", 3}}), "base.mesh = 3: must be an object");
  EXPECT_ERROR(one_case({{"geometry", {{"length", nullptr}}}}), "cases[0].geometry.length = null: must be a number");
}

TEST(ProtocolErrors, Integers) {
  EXPECT_ERROR(two_cases({{"time", {{"cycles", 2.5}}}}), "base.time.cycles = 2.5: must be an integer");
  EXPECT_ERROR(two_cases({{"sections", {{"samples", 10.5}}}}), "base.sections.samples = 10.5: must be an integer");
  EXPECT_ERROR(two_cases({{"output", {{"checkpoint_every", "10"}}}}), "base.output.checkpoint_every = \"10\": must be an integer");
  EXPECT_ERROR(two_cases({{"coupling", {{"max_iterations", 1e12}}}}), "base.coupling.max_iterations = 1000000000000.0: must be an integer");
  EXPECT_ERROR(two_cases({{"fluid", {{"refactorisation_interval", true}}}}),
               "base.fluid.refactorisation_interval = true: must be an integer");
  // an integral value written as a float is an integer
  EXPECT_EQ(study::config_from_json({{"time", {{"cycles", 3.0}}}}, "x").time.cycles, 3);
}

TEST(ProtocolErrors, UnknownKeys) {
  EXPECT_ERROR(one_case({{"valve", {{"blok_deg", 10}}}}), "cases[0].valve.blok_deg: unknown key (did you mean \"block_deg\"?)");
  EXPECT_ERROR(two_cases({{"valvee", json::object()}}), "base.valvee: unknown key (did you mean \"valve\"?)");
  EXPECT_ERROR(one_case({{"grdae", 1}}), "cases[0].grdae: unknown key (did you mean \"grade\"?)");
  json p = two_cases();
  p["sweeep"] = json::object();
  EXPECT_ERROR(p, "sweeep: unknown key (did you mean \"sweep\"?)");
  p = two_cases();
  p["checks"] = {{{"quantity", "el_true"}, {"expected", "increasing"}, {"tolerance", 0.1}}};
  EXPECT_ERROR(p, "checks[0].tolerance: unknown key (did you mean \"tie_tolerance\"?)");
  // no suggestion for something unrelated
  const std::string m = error_of(one_case({{"valve", {{"zzzzzzzz", 1}}}}));
  EXPECT_NE(m.find("cases[0].valve.zzzzzzzz: unknown key"), std::string::npos) << m;
  EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
}

TEST(ProtocolErrors, Names) {
  json p = two_cases();
  p["cases"][1]["name"] = "../x";
  EXPECT_ERROR(p, "cases[1].name = \"../x\": must match [A-Za-z0-9][A-Za-z0-9_.-]* (at most 64 characters)");
  p["cases"][1]["name"] = std::string(65, 'a');
  EXPECT_ERROR(p, "cases[1].name = \"aaaa");
  EXPECT_ERROR(p, "(at most 64 characters)");
  p["cases"][1]["name"] = std::string(64, 'a');
  EXPECT_EQ(error_of(p), "");
  p["cases"][1]["name"] = "Report";
  EXPECT_ERROR(p, "cases[1].name = \"Report\": is reserved (the report folder)");
  p["cases"][1]["name"] = 7;
  EXPECT_ERROR(p, "cases[1].name = 7: must be a string");
  p["cases"][1].erase("name");
  EXPECT_ERROR(p, "cases[1].name: required");
  p = two_cases();
  p["name"] = "report";
  EXPECT_ERROR(p, "name = \"report\": is reserved");
  EXPECT_EQ(error_of(json::object()), "");  // a valid empty protocol (one default case named "t")
  EXPECT_NE(error_of(json::object(), "my protocol").find("name = \"my protocol\": must match"), std::string::npos);
}

TEST(ProtocolErrors, DuplicateCaseName) {
  json p = {{"cases", {{{"name", "case1"}}, {{"name", "b"}}, {{"name", "c"}}, {{"name", "case1"}}}}};
  EXPECT_ERROR(p, "cases[3].name = \"case1\": duplicate case name (also cases[0])");
}

TEST(ProtocolErrors, UnknownQuantity) {
  json p = two_cases();
  p["checks"] = {{{"quantity", "el_true"}, {"expected", "increasing"}},
                 {{"quantity", "eoa_doplper"}, {"expected", "decreasing"}}};
  EXPECT_ERROR(p, "checks[1].quantity = \"eoa_doplper\": unknown quantity (did you mean \"eoa_doppler\"?)");
}

TEST(ProtocolErrors, Sweep) {
  json p = {{"sweep", {{"parameters", {{"valve.blok_deg", {10, 20}}}}}}};
  EXPECT_ERROR(p, "sweep.parameters.valve.blok_deg: no such parameter (did you mean \"valve.block_deg\"?)");
  p = {{"sweep", {{"parameters", {{"valve.block_deg", {10, 95}}}}}}};
  EXPECT_ERROR(p, "sweep.parameters.valve.block_deg[1] = 95: must lie in (0, 90)");
  p = {{"sweep", {{"parameters", {{"valve.block_deg", {10, "x"}}}}}}};
  EXPECT_ERROR(p, "sweep.parameters.valve.block_deg[1] = \"x\": must be a number");
  p = {{"sweep", {{"parameters", {{"valve.block_deg", {10, 20, 10}}}}}}};
  EXPECT_ERROR(p, "sweep.parameters.valve.block_deg[2] = 10: duplicate value (also sweep.parameters.valve.block_deg[0])");
  p = {{"sweep", {{"parameters", {{"valve.block_deg", json::array()}}}}}};
  EXPECT_ERROR(p, "sweep.parameters.valve.block_deg = []: must be a non-empty array");
  p = {{"sweep", {{"parameters", {{"valve.prescribed_deg", {{90, 10}}}}}}}};
  EXPECT_ERROR(p, "sweep.parameters.valve.prescribed_deg: cannot be swept");
  p = {{"sweep", {{"parameters", {{"valve.block_deg", {10, 20}}}}, {"grade", "valve.fixed_deg"}}}};
  EXPECT_ERROR(p, "sweep.grade = \"valve.fixed_deg\": not a swept parameter");
  p = {{"sweep", {{"parameters", json::object()}}}};
  EXPECT_ERROR(p, "sweep.parameters = {}: must be a non-empty object");
  p = {{"sweep", {{"grade", "valve.block_deg"}}}};
  EXPECT_ERROR(p, "sweep.parameters: required");
  p = {{"cases", {{{"name", "a"}}}}, {"sweep", {{"parameters", {{"valve.block_deg", {10, 20}}}}, {"name", "s"}}}};
  EXPECT_ERROR(p, "sweep.name = \"s\": only for a sweep of the base");
  p = {{"cases", {{{"name", "a"}, {"grade", 1}}}}, {"sweep", {{"parameters", {{"valve.block_deg", {10, 20}}}}, {"grade", "valve.block_deg"}}}};
  EXPECT_ERROR(p, "cases[0].grade = 1.0: conflicts with sweep.grade");
  p = {{"sweep", {{"parameters", {{"inlet.p0", {1e300}}}}}}};
  EXPECT_EQ(study::parse_protocol(p, "t").cases.at(0).name, "t_p0_1e300");  // '+' dropped
  p = {{"name", std::string(60, 'p')}, {"sweep", {{"parameters", {{"valve.block_deg", {10}}}}}}};
  EXPECT_ERROR(p, "(at most 64 characters) (a generated case name)");
}

TEST(ProtocolErrors, OriginOfTheValue) {
  // from base, not overridden: the base path, with the case named
  EXPECT_ERROR(two_cases({{"valve", {{"block_deg", 95}}}}), "base.valve.block_deg = 95: must lie in (0, 90) (case \"a\")");
  // the case path when the case overrides it
  json p = two_cases({{"valve", {{"block_deg", 30}}}});
  p["cases"][1]["valve"] = {{"max_deg", 20}};
  EXPECT_ERROR(p, "cases[1].valve.max_deg = 20: must lie in (30, 90]");
  // a default that a given value makes invalid: the case path, marked as a default
  EXPECT_ERROR(one_case({{"geometry", {{"length", 3.0}}}}),
               "cases[0].sections.aorta_x = 5.0: must lie in (2.8, 3) (valve.hinge_x + valve.length < aorta_x < geometry.length) (default value)");
  // a base-only protocol names base paths
  EXPECT_ERROR(json({{"base", {{"mesh", {{"h", 0.5}}}}}}), "base.mesh.h = 0.5: must lie in (0, 0.25]");
  EXPECT_ERROR(json({{"base", {{"geometry", {{"length", 3.0}}}}}}), "base.sections.aorta_x = 5.0: must lie in (2.8, 3)");
  // config_from_json: the given prefix
  try {
    study::config_from_json({{"valve", {{"block_deg", 95}}}}, "x");
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_STREQ(e.what(), "x.valve.block_deg = 95: must lie in (0, 90)");
  }
}

TEST(ProtocolErrors, NonFinite) {
  EXPECT_ERROR(two_cases({{"fluid", {{"rho", std::numeric_limits<double>::quiet_NaN()}}}}),
               "base.fluid.rho = null: must be a finite number");  // NaN dumps as null
  EXPECT_ERROR(two_cases({{"inlet", {{"p0", std::numeric_limits<double>::infinity()}}}}), "base.inlet.p0 = null: must be a finite number");
  json p = two_cases();
  p["cases"][0]["grade"] = std::numeric_limits<double>::infinity();
  EXPECT_ERROR(p, "cases[0].grade = null: must be a finite number");
  p["cases"][0]["grade"] = "1";
  EXPECT_ERROR(p, "cases[0].grade = \"1\": must be a number");
}

TEST(ProtocolErrors, Geometry) {
  EXPECT_ERROR(one_case({{"geometry", {{"length", 0}}}}), "cases[0].geometry.length = 0: must lie in (0, 1000]");
  EXPECT_ERROR(one_case({{"geometry", {{"height", -1}}}}), "cases[0].geometry.height = -1: must lie in (0, 100]");
  EXPECT_ERROR(one_case({{"geometry", {{"sinus", true}, {"sinus_amplitude", 1}}}}),
               "cases[0].geometry.sinus_amplitude = 1: must lie in [0, 1)");
  EXPECT_ERROR(one_case({{"geometry", {{"sinus", true}, {"sinus_start", 0}}}}), "cases[0].geometry.sinus_start = 0: must be positive");
  EXPECT_ERROR(one_case({{"geometry", {{"sinus", true}, {"sinus_length", 4.5}}}}),
               "cases[0].geometry.sinus_length = 4.5: must lie in (0, 4]");
  // every key's own range is checked, used or not; the rules between keys only where they apply
  EXPECT_ERROR(one_case({{"geometry", {{"sinus_amplitude", 1.5}}}}), "cases[0].geometry.sinus_amplitude = 1.5: must lie in [0, 1)");
  EXPECT_EQ(error_of(one_case({{"geometry", {{"sinus_start", 5.5}, {"sinus_length", 3}}}})), "");
}

TEST(ProtocolErrors, MeshAndFluid) {
  EXPECT_ERROR(one_case({{"mesh", {{"h", 0}}}}), "cases[0].mesh.h = 0: must lie in (0, 0.25]");
  EXPECT_ERROR(one_case({{"mesh", {{"refinement", 0.5}}}}), "cases[0].mesh.refinement = 0.5: must lie in [1, 64]");
  EXPECT_ERROR(one_case({{"mesh", {{"refinement", 2}, {"refine_begin", 3}, {"refine_end", 3}}}}),
               "cases[0].mesh.refine_end = 3: must lie in (3, 6]");
  EXPECT_EQ(error_of(one_case({{"mesh", {{"refinement", 1}, {"refine_begin", 3}, {"refine_end", 1}}}})), "");
  EXPECT_ERROR(one_case({{"mesh", {{"refine_y_end", 1.5}}}}), "cases[0].mesh.refine_y_end = 1.5: must lie in [0, 1]");
  EXPECT_ERROR(one_case({{"mesh", {{"refine_y_end", 0.5}}}}),
               "cases[0].mesh.refine_y_end = 0.5: refines the rows by mesh.refinement: it needs mesh.refinement > 1");
  EXPECT_EQ(error_of(one_case({{"mesh", {{"refinement", 2}, {"refine_begin", 1}, {"refine_end", 3}, {"refine_y_end", 0.5}}}})), "");
  EXPECT_ERROR(one_case({{"mesh", {{"leaflet_refinement", 0.5}}}}),
               "cases[0].mesh.leaflet_refinement = 0.5: must lie in [1, 64]");
  EXPECT_ERROR(one_case({{"mesh", {{"leaflet_margin", -0.1}}}}), "cases[0].mesh.leaflet_margin = -0.1: must lie in [0, 1]");
  EXPECT_ERROR(one_case({{"mesh", {{"leaflet_refinement", 2}, {"refinement", 2}, {"refine_begin", 1}, {"refine_end", 3}}}}),
               "cases[0].mesh.leaflet_refinement = 2: must be 1 when mesh.refinement > 1");
  EXPECT_ERROR(one_case({{"mesh", {{"leaflet_refinement", 2}}}, {"valve", {{"mode", "none"}}}}),
               "cases[0].mesh.leaflet_refinement = 2: refines about the leaflet: it needs a valve");
  EXPECT_EQ(error_of(one_case({{"mesh", {{"leaflet_refinement", 3}, {"leaflet_margin", 0.05}}}})), "");
  EXPECT_ERROR(one_case({{"fluid", {{"rho", 0}}}}), "cases[0].fluid.rho = 0: must be positive");
  EXPECT_ERROR(one_case({{"fluid", {{"eta", -0.03}}}}), "cases[0].fluid.eta = -0.03: must be positive");
  EXPECT_ERROR(one_case({{"fluid", {{"pressure_stabilisation", -0.1}}}}),
               "cases[0].fluid.pressure_stabilisation = -0.1: must be at least 1e-06");
  EXPECT_ERROR(one_case({{"fluid", {{"refactorisation_interval", 0}}}}),
               "cases[0].fluid.refactorisation_interval = 0: must be at least 1");
}

TEST(ProtocolErrors, Inlet) {
  EXPECT_ERROR(one_case({{"inlet", {{"t1", 0}}}}), "cases[0].inlet.t1 = 0: must be positive");
  EXPECT_ERROR(one_case({{"inlet", {{"t2", 0.3}}}}), "cases[0].inlet.t2 = 0.3: must be greater than inlet.t1 (0.3)");
  EXPECT_ERROR(one_case({{"inlet", {{"t3", 0.35}}}}), "cases[0].inlet.t3 = 0.35: must be at least inlet.t2 (0.4)");
  EXPECT_ERROR(one_case({{"inlet", {{"t4", 0.7}}}}), "cases[0].inlet.t4 = 0.7: must be greater than inlet.t3 (0.7)");
  EXPECT_EQ(error_of(one_case({{"inlet", {{"t2", 0.5}, {"t3", 0.5}}}})), "");  // t2 = t3 allowed
}

TEST(ProtocolErrors, Valve) {
  EXPECT_ERROR(one_case({{"valve", {{"block_deg", 0}}}}), "cases[0].valve.block_deg = 0: must lie in (0, 90)");
  EXPECT_ERROR(one_case({{"valve", {{"block_deg", 90}}}}), "cases[0].valve.block_deg = 90: must lie in (0, 90)");
  EXPECT_ERROR(one_case({{"valve", {{"max_deg", 45}}}}), "cases[0].valve.max_deg = 45: must lie in (45, 90]");
  EXPECT_ERROR(one_case({{"valve", {{"theta0_deg", 30}}}}), "cases[0].valve.theta0_deg = 30: must lie in [45, 90]");
  EXPECT_ERROR(one_case({{"valve", {{"fixed_deg", 0}}}}), "cases[0].valve.fixed_deg = 0: must lie in (0, 90]");
  EXPECT_ERROR(one_case({{"valve", {{"length", 1.0}}}}), "cases[0].valve.length = 1.0: must lie in (0, 1)");
  EXPECT_ERROR(one_case({{"valve", {{"inertia", 0}}}}), "cases[0].valve.inertia = 0: must be positive");
  EXPECT_ERROR(one_case({{"valve", {{"hinge_x", 6}}}}), "cases[0].valve.hinge_x = 6: must lie in (0, 6)");
  EXPECT_ERROR(one_case({{"valve", {{"hinge_y", 1.2}}}}), "cases[0].valve.hinge_y = 1.2: must lie in (0.8, 1]");
  const json pv = {{"mode", "prescribed"}, {"prescribed_times", {0, 0.4}}, {"prescribed_deg", {90, 20}}};
  json v = pv;
  v["prescribed_times"] = {0};
  v["prescribed_deg"] = {90};
  EXPECT_ERROR(one_case({{"valve", v}}), "cases[0].valve.prescribed_times = [0]: needs at least 2 points");
  v = pv;
  v["prescribed_deg"] = {90, 20, 30};
  EXPECT_ERROR(one_case({{"valve", v}}), "cases[0].valve.prescribed_deg = [90,20,30]: must have as many values as valve.prescribed_times (2)");
  v = pv;
  v["prescribed_times"] = {0.1, 0.4};
  EXPECT_ERROR(one_case({{"valve", v}}), "cases[0].valve.prescribed_times[0] = 0.1: must start at 0");
  v = pv;
  v["prescribed_times"] = {0, 0.4, 0.4};
  v["prescribed_deg"] = {90, 20, 30};
  EXPECT_ERROR(one_case({{"valve", v}}), "cases[0].valve.prescribed_times[2] = 0.4: must be greater than the previous time (0.4)");
  v = pv;
  v["prescribed_deg"] = {90, 95};
  EXPECT_ERROR(one_case({{"valve", v}}), "cases[0].valve.prescribed_deg[1] = 95: must lie in (0, 90]");
  EXPECT_ERROR(one_case({{"valve", {{"mode", "prescribed"}}}}),
               "cases[0].valve.prescribed_times = []: needs at least 2 points for valve.mode prescribed (default value)");
  // the prescribed arrays are not required in the other modes
  EXPECT_EQ(error_of(one_case({{"valve", {{"prescribed_times", {5}}}}})), "");
}

TEST(ProtocolErrors, CouplingAndTime) {
  EXPECT_ERROR(one_case({{"coupling", {{"relaxation", 0}}}}), "cases[0].coupling.relaxation = 0: must lie in [0.05, 1]");
  EXPECT_ERROR(one_case({{"coupling", {{"relaxation", 1.5}}}}), "cases[0].coupling.relaxation = 1.5: must lie in [0.05, 1]");
  EXPECT_ERROR(one_case({{"coupling", {{"tolerance", 0}}}}), "cases[0].coupling.tolerance = 0: must lie in (0, 1)");
  EXPECT_ERROR(one_case({{"coupling", {{"absolute_tolerance", -1e-8}}}}), "cases[0].coupling.absolute_tolerance = -1e-08: must be positive");
  EXPECT_ERROR(one_case({{"coupling", {{"max_iterations", 0}}}}), "cases[0].coupling.max_iterations = 0: must lie in [1, 10000]");
  EXPECT_ERROR(one_case({{"coupling", {{"augmented_solve", "cg"}}}}),
               "cases[0].coupling.augmented_solve = \"cg\": must be one of \"monolithic\", \"bordered\", \"adaptive\"");
  EXPECT_ERROR(one_case({{"coupling", {{"acceleration", "anderson"}}}}),
               "cases[0].coupling.acceleration = \"anderson\": must be one of \"aitken\", \"constant\"");
  EXPECT_ERROR(one_case({{"fluid", {{"pressure_stabilisation_form", "orthogonal"}}}}),
               "cases[0].fluid.pressure_stabilisation_form = \"orthogonal\": must be one of \"full\", \"projected\"");
  EXPECT_ERROR(one_case({{"time", {{"dt", 0.2}}}}), "cases[0].time.dt = 0.2: must lie in (0, 0.1]");
  EXPECT_ERROR(one_case({{"time", {{"cycles", 0}}}}), "cases[0].time.cycles = 0: must lie in [1, 1000]");
  EXPECT_ERROR(one_case({{"time", {{"t_end", 3.0}}}}), "cases[0].time.t_end = 3.0: is derived for a periodic inlet");
  EXPECT_EQ(error_of(one_case({{"time", {{"t_end", 4.0}}}})), "");  // consistent: accepted
  EXPECT_ERROR(one_case({{"inlet", {{"kind", "constant"}}}}),
               "cases[0].time.t_end: required (> 0) for a transient run with inlet.kind \"constant\"");
  EXPECT_ERROR(one_case({{"inlet", {{"kind", "constant"}}}, {"time", {{"t_end", 0}}}}), "cases[0].time.t_end = 0: must be positive");
}

TEST(ProtocolErrors, Steady) {
  const json steady = {{"time", {{"mode", "steady"}}}, {"fluid", {{"convection", false}}},
                       {"valve", {{"mode", "fixed"}}}, {"inlet", {{"kind", "constant"}}}};
  EXPECT_EQ(error_of(one_case(steady)), "");
  json s = steady;
  s["fluid"].erase("convection");
  EXPECT_ERROR(one_case(s), "cases[0].fluid.convection = true: must be false for time.mode \"steady\" (a Stokes solve) (default value)");
  s = steady;
  s["valve"]["mode"] = "free";
  EXPECT_ERROR(one_case(s), "cases[0].valve.mode = \"free\": must be \"fixed\" or \"none\" for time.mode \"steady\"");
  s = steady;
  s["inlet"]["kind"] = "paper_pulse";
  EXPECT_ERROR(one_case(s), "cases[0].inlet.kind = \"paper_pulse\": must be \"constant\" for time.mode \"steady\"");
  s = steady;
  s["time"]["t_end"] = 1.0;
  EXPECT_ERROR(one_case(s), "cases[0].time.t_end = 1.0: must be 0 (or absent)");
  s = steady;
  s["output"] = {{"snapshot_times", {0.5}}};
  EXPECT_ERROR(one_case(s), "cases[0].output.snapshot_times[0] = 0.5: must lie in [0, time.t_end] = [0, 0]");
}

TEST(ProtocolErrors, SectionsOutputLimits) {
  EXPECT_ERROR(one_case({{"sections", {{"ventricle_x", 2.5}}}}), "cases[0].sections.ventricle_x = 2.5: must lie in (0, 2)");
  EXPECT_ERROR(one_case({{"sections", {{"aorta_x", 2.5}}}}), "cases[0].sections.aorta_x = 2.5: must lie in (2.8, 6)");
  EXPECT_ERROR(one_case({{"sections", {{"aorta_x", 6}}}}), "cases[0].sections.aorta_x = 6: must lie in (2.8, 6)");
  EXPECT_ERROR(one_case({{"sections", {{"doppler_x", 7}}}}), "cases[0].sections.doppler_x = 7: must lie in (0, 6)");
  EXPECT_ERROR(one_case({{"sections", {{"spacing", 0}}}}), "cases[0].sections.spacing = 0: must lie in (0, 1]");
  EXPECT_ERROR(one_case({{"surface", {{"spacing_factor", 0.2}}}}), "cases[0].surface.spacing_factor = 0.2: must lie in [0.5, 10]");
  EXPECT_ERROR(one_case({{"sections", {{"vena_contracta_tolerance", 0.2}}}}),
               "cases[0].sections.vena_contracta_tolerance = 0.2: must lie in [0, 0.1]");
  EXPECT_ERROR(one_case({{"sections", {{"vena_contracta", "cw"}}}}),
               "cases[0].sections.vena_contracta = \"cw\": must be one of \"peak_flow_section\", \"envelope\"");
  EXPECT_ERROR(one_case({{"sections", {{"samples", 2}}}}), "cases[0].sections.samples = 2: must be 0 (automatic) or at least 3");
  EXPECT_EQ(error_of(one_case({{"sections", {{"samples", 3}}}})), "");
  EXPECT_ERROR(one_case({{"output", {{"snapshot_times", {1.0, 5.0}}}}}),
               "cases[0].output.snapshot_times[1] = 5.0: must lie in [0, time.t_end] = [0, 4]");
  EXPECT_ERROR(one_case({{"output", {{"snapshot_times", {-1.0}}}}}), "cases[0].output.snapshot_times[0] = -1.0: must be at least 0");
  EXPECT_ERROR(one_case({{"output", {{"snapshot_times", {2.0, 1.0}}}}}),
               "cases[0].output.snapshot_times[1] = 1.0: must be greater than the previous time (2)");
  EXPECT_ERROR(one_case({{"output", {{"checkpoint_every", -1}}}}), "cases[0].output.checkpoint_every = -1: must be at least 0");
  EXPECT_ERROR(one_case({{"limits", {{"wall_time_s", 0}}}}), "cases[0].limits.wall_time_s = 0: must be positive");
}

TEST(ProtocolErrors, TopLevel) {
  EXPECT_ERROR(json::array(), "a protocol must be a JSON object (found array)");
  json p = two_cases();
  p["schema_version"] = 2;
  EXPECT_ERROR(p, "schema_version = 2: unsupported");
  p["schema_version"] = 1;
  EXPECT_EQ(error_of(p), "");
  p["name"] = 3;
  EXPECT_ERROR(p, "name = 3: must be a string");
  p = two_cases();
  p["description"] = json::array();
  EXPECT_ERROR(p, "description = []: must be a string");
  EXPECT_ERROR(json({{"base", 1}}), "base = 1: must be an object");
  EXPECT_ERROR(json({{"cases", json::array()}}), "cases = []: must contain at least one case");
  EXPECT_ERROR(json({{"cases", json::object()}}), "cases = {}: must be an array");
  EXPECT_ERROR(json({{"cases", {1}}}), "cases[0] = 1: must be an object");
  p = two_cases();
  p["checks"] = json::object();
  EXPECT_ERROR(p, "checks = {}: must be an array");
}

TEST(ProtocolErrors, Checks) {
  json p = two_cases();
  p["cases"].push_back({{"name", "ungraded"}});
  const auto with_check = [&](json check) {
    json q = p;
    q["checks"] = {{{"quantity", "el_true"}, {"expected", "increasing"}}, check};
    return q;
  };
  EXPECT_ERROR(with_check({{"quantity", "elco"}, {"expected", "decreasing"}, {"cases", {"a", "ungraded"}}}),
               "checks[1].cases[1] = \"ungraded\": the case has no grade");
  EXPECT_ERROR(with_check({{"quantity", "elco"}, {"expected", "decreasing"}, {"cases", {"a", "bb"}}}),
               "checks[1].cases[1] = \"bb\": no such case (did you mean \"b\"?)");
  EXPECT_ERROR(with_check({{"quantity", "elco"}, {"expected", "decreasing"}, {"cases", {"a"}}}),
               "checks[1].cases = [\"a\"]: a ranking needs at least 2 cases");
  EXPECT_ERROR(with_check({{"quantity", "elco"}, {"expected", "decreasing"}, {"cases", {"a", "a"}}}),
               "checks[1].cases[1] = \"a\": listed twice (also checks[1].cases[0])");
  EXPECT_ERROR(with_check({{"quantity", "elco"}, {"expected", "down"}}), "checks[1].expected = \"down\": must be \"increasing\" or \"decreasing\"");
  EXPECT_ERROR(with_check({{"quantity", "elco"}}), "checks[1].expected: required");
  EXPECT_ERROR(with_check({{"expected", "down"}}), "checks[1].quantity: required");
  EXPECT_ERROR(with_check({{"quantity", "elco"}, {"expected", "decreasing"}, {"tie_tolerance", 1}}),
               "checks[1].tie_tolerance = 1: must lie in [0, 1)");
  EXPECT_ERROR(with_check({{"quantity", "elco"}, {"expected", "decreasing"}, {"tie_tolerance", -0.1}}),
               "checks[1].tie_tolerance = -0.1: must lie in [0, 1)");
  EXPECT_ERROR(with_check({{"quantity", "elco"}, {"expected", "decreasing"}, {"cases", "a"}}),
               "checks[1].cases = \"a\": must be an array of case names");
  EXPECT_ERROR(with_check({{"quantity", 3}, {"expected", "decreasing"}}), "checks[1].quantity = 3: must be a string");
  // fewer than two graded cases for an implicit case list
  json one = {{"cases", {{{"name", "a"}, {"grade", 1}}, {{"name", "b"}}}},
              {"checks", {{{"quantity", "el_true"}, {"expected", "increasing"}}}}};
  EXPECT_ERROR(one, "checks[0]: a ranking needs at least 2 cases with a grade (the protocol has 1)");
  // equal grades cannot be ranked
  json same = {{"cases", {{{"name", "a"}, {"grade", 1}}, {{"name", "b"}, {"grade", 1}}}},
               {"checks", {{{"quantity", "el_true"}, {"expected", "increasing"}}}}};
  EXPECT_ERROR(same, "checks[0]: case \"b\" has the same grade (1) as case \"a\": a ranking needs distinct grades");
  same["checks"][0]["cases"] = {"a", "b"};
  EXPECT_ERROR(same, "checks[0].cases[1] = \"b\": has the same grade (1) as case \"a\"");
}

// ---- files -------------------------------------------------------------------------------------

TEST(ProtocolFile, Unreadable) {
  const auto missing = std::filesystem::path(::testing::TempDir()) / "no_such_protocol.json";
  try {
    study::read_protocol(missing);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot read the protocol: no such file");
    EXPECT_EQ(e.file(), missing.string());
  }
  try {
    study::read_protocol(::testing::TempDir());
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
}

TEST(ProtocolFile, SyntaxErrorNamesLineAndColumn) {
  const auto file = write_file("syntax_error.json", "{\n  \"cases\": [\n    {\"name\": \"a\" \"grade\": 1}\n  ]\n}\n");
  try {
    study::read_protocol(file);
    FAIL();
  } catch (const ProtocolError& e) {
    const std::string m = e.what();
    // the column of the last character of the offending token ("grade" ends at column 24)
    EXPECT_EQ(m.rfind(file.string() + ": invalid JSON at line 3, column 24: ", 0), 0u) << m;
    EXPECT_NE(m.find("syntax error"), std::string::npos) << m;
  }
}

TEST(ProtocolFile, DuplicateKey) {
  const auto file = write_file("duplicate_key.json",
                               R"({"cases": [{"name": "a"}, {"name": "b", "valve": {"block_deg": 10, "block_deg": 20}}]})");
  try {
    study::read_protocol(file);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.path(), "cases[1].valve.block_deg");
    EXPECT_NE(std::string(e.what()).find(file.string() + ": cases[1].valve.block_deg: duplicate key"), std::string::npos)
        << e.what();
  }
  // the same key in different objects is fine
  const auto fine = write_file("same_key_fine.json",
                               R"({"base": {"output": {"snapshot_times": [1, 2]}, "valve": {"block_deg": 10}},
                                   "cases": [{"name": "a", "valve": {"block_deg": 20}}, {"name": "b", "valve": {"block_deg": 30}}]})");
  EXPECT_EQ(study::read_protocol(fine).cases.size(), 2u);
}

TEST(ProtocolFile, ValidationErrorNamesTheFileAndStemIsTheName) {
  const auto file = write_file("my_study.json", R"({"cases": [{"name": "a", "mesh": {"h": "fine"}}]})");
  try {
    study::read_protocol(file);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": cases[0].mesh.h = \"fine\": must be a number");
    EXPECT_EQ(e.path(), "cases[0].mesh.h");
  }
  const auto good = write_file("my_study2.json", R"({"base": {"valve": {"block_deg": 20}}})");
  const auto p = study::read_protocol(good);
  EXPECT_EQ(p.name, "my_study2");
  EXPECT_EQ(p.cases.at(0).name, "my_study2");
}

TEST(ProtocolFile, HugeNumberIsRejected) {
  const auto file = write_file("huge.json", "{\"cases\": [{\"name\": \"a\",\n  \"inlet\": {\"p0\": 1e400}}]}");
  try {
    study::read_protocol(file);
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": invalid JSON at line 2, column 19: number overflow parsing '1e400'");
  }
}

}  // namespace

// The aorta's size, the flow-driven inlet and the periodicity stop: their rules name the key.
TEST(ProtocolErrors, AortaFlowInletAndPeriodicity) {
  const auto c = study::config_from_json({{"geometry", {{"aorta_height", 0.9}}}}, "x");
  EXPECT_DOUBLE_EQ(c.geometry.aorta_height, 0.9);
  EXPECT_DOUBLE_EQ(study::config_from_json(json::object(), "x").geometry.aorta_height, 1.0);  // derived: height
  EXPECT_ERROR(one_case({{"geometry", {{"aorta_height", 1.3}, {"aorta_start", 4.8}}}}),
               "cases[0].geometry.aorta_start = 4.8: must lie in (2, 4.5)");
  EXPECT_ERROR(one_case({{"geometry", {{"aorta_height", 0.5}}}}),
               "cases[0].geometry.aorta_height = 0.5: must exceed valve.length (0.8)");
  EXPECT_ERROR(one_case({{"inlet", {{"kind", "ejection_flow"}, {"ejection_time", 0.7}, {"closing_time", 0.2}}}}),
               "cases[0].inlet.closing_time = 0.2: inlet.ejection_time + closing_time must not exceed the period");
  EXPECT_EQ(error_of(one_case({{"inlet", {{"kind", "ejection_flow"}, {"stroke_volume", 20}}}})), "");
  EXPECT_ERROR(one_case({{"time", {{"periodicity", 0.01}, {"min_cycles", 6}}}}),
               "cases[0].time.min_cycles = 6: must be at most time.cycles (5)");
  EXPECT_ERROR(one_case({{"inlet", {{"kind", "constant"}}}, {"time", {{"t_end", 1.0}, {"periodicity", 0.01}}}}),
               "cases[0].time.periodicity = 0.01: must be 0 unless the run is transient with a periodic inlet");
  EXPECT_ERROR(one_case({{"time", {{"average_cycles", 6}}}}),
               "cases[0].time.average_cycles = 6: must be at most time.cycles (5)");
  EXPECT_ERROR(one_case({{"time", {{"periodicity", 0.01}, {"min_cycles", 2}, {"average_cycles", 3}}}}),
               "cases[0].time.average_cycles = 3: must be at most time.min_cycles (2) with a periodicity stop");
  EXPECT_ERROR(one_case({{"inlet", {{"kind", "constant"}}}, {"time", {{"t_end", 1.0}, {"average_cycles", 2}}}}),
               "cases[0].time.average_cycles = 2: must be 1 unless the run is transient with a periodic inlet");
  EXPECT_EQ(error_of(one_case({{"time", {{"average_cycles", 5}}}})), "");
}

// coupling.augmented_solve reaches the engine: the adaptive solve by default, the bordered and the
// monolithic ones when asked (docs/numerics.md, "Ways to solve the augmented system").
TEST(Resolve, TheAugmentedSolveReachesTheEngine) {
  const auto by_default = study::config_from_json(json::object(), "x");
  EXPECT_EQ(study::to_case_input(by_default, {}).coupling.augmented_solve, engine::AugmentedSolve::adaptive);
  const auto monolithic = study::config_from_json({{"coupling", {{"augmented_solve", "monolithic"}}}}, "x");
  EXPECT_EQ(study::to_case_input(monolithic, {}).coupling.augmented_solve, engine::AugmentedSolve::monolithic);
  const auto bordered = study::config_from_json({{"coupling", {{"augmented_solve", "bordered"}}}}, "x");
  EXPECT_EQ(study::to_case_input(bordered, {}).coupling.augmented_solve, engine::AugmentedSolve::bordered);
  // And the refactorisation by cost that goes with it (protocol default 15, the engine's 0).
  EXPECT_EQ(study::to_case_input(by_default, {}).fluid.linear_solver.refactorisation_cost, 15.0);
  EXPECT_EQ(engine::LinearSolverParams{}.refactorisation_cost, 0.0);
  const auto scheduled = study::config_from_json({{"fluid", {{"refactorisation_cost", 0}}}}, "x");
  EXPECT_EQ(study::to_case_input(scheduled, {}).fluid.linear_solver.refactorisation_cost, 0.0);
}

// mesh.refine_y_end reaches the mesh: with the band refined by 2, the rows from the axis up to
// 0.6 of the height are h/2 high (the lowest row of the built mesh), the top row h high; without
// it every row is h high. The protocol's size estimate holds the mesh built (within 15 %).
TEST(Resolve, TheRefinedRowsReachTheMesh) {
  const json band = {{"mesh", {{"h", 0.0625}, {"refinement", 2}, {"refine_begin", 1.5}, {"refine_end", 3.5}}}};
  json rows = band;
  rows["mesh"]["refine_y_end"] = 0.6;
  const auto lowest_and_top_row = [](const json& config) {
    const engine::Mesh mesh = engine::make_half_channel(study::to_case_input(study::config_from_json(config, "x"), {}).mesh);
    double lowest = 1e300, highest = -1e300;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      const double y = mesh.vertices[v].y();
      if (y > 1e-12) lowest = std::min(lowest, y);
      if (y < 1.0 - 1e-12) highest = std::max(highest, y);
    }
    return std::tuple{lowest, 1.0 - highest, mesh.num_triangles()};
  };
  const auto [band_lowest, band_top, band_triangles] = lowest_and_top_row(band);
  const auto [rows_lowest, rows_top, rows_triangles] = lowest_and_top_row(rows);
  EXPECT_NEAR(band_lowest, 0.0625, 1e-9);
  EXPECT_NEAR(rows_lowest, 0.03125, 0.002);
  EXPECT_NEAR(rows_top, 0.0625, 0.004);
  EXPECT_GT(rows_triangles, 1.5 * band_triangles);
  const double estimate = study::detail::estimated_triangles(study::config_from_json(rows, "x"));
  EXPECT_NEAR(estimate / rows_triangles, 1.0, 0.15) << estimate << " " << rows_triangles;
}
