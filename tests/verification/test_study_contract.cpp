// The study's result files as docs/results.md specifies them: a small real study (a short
// inlet pulse of period 0.1 s, coarse mesh, two free-leaflet cases (stops at 84° and 88°: the
// leaflet opens only to about 81° in such a short pulse) and one steady fixed-leaflet
// case) is run through the driver, then every file is read back the way the reports read it.
// Also: a rerun skips complete cases and reproduces the numbers; a killed case resumes from its
// checkpoint and ends with files identical to an uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "contract/csv.hpp"
#include "contract/quantities.hpp"
#include "study/case_indices.hpp"
#include "study/case_runner.hpp"
#include "study/cycle_table.hpp"
#include "study/json_io.hpp"
#include "study/protocol.hpp"
#include "study/section_plan.hpp"
#include "study/study_run.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace study;

namespace {

// The guard checks el_true (the primary truth): with the enriched pressure the nearly closed 88°
// valve passes less flow than the 84° one in this short pulse, so the whole domain's viscous
// dissipation is not ordered (2.93 vs 2.61 erg/cm over the last cycle) while el_true is (47.3 < 69.7).
json short_pulse_protocol() {
  return json::parse(R"({
    "name": "contract",
    "description": "contract test: <b>short</b> pulse",
    "base": {
      "mesh": {"h": 0.0625},
      "inlet": {"kind": "paper_pulse", "t1": 0.04, "t2": 0.05, "t3": 0.09, "t4": 0.1},
      "time": {"dt": 0.001, "cycles": 2},
      "output": {"checkpoint_every": 37}
    },
    "cases": [
      {"name": "mild", "grade": 1, "valve": {"block_deg": 84}},
      {"name": "severe", "grade": 2, "valve": {"block_deg": 88}},
      {"name": "steady45", "time": {"mode": "steady"}, "fluid": {"convection": false},
       "inlet": {"kind": "constant", "pressure": 500}, "valve": {"mode": "fixed", "fixed_deg": 45}}
    ],
    "checks": [{"quantity": "el_true", "expected": "increasing", "cases": ["mild", "severe"]}]
  })");
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> header_of(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  return cells;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("avs_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(folder);
  return folder;
}

class StudyContract : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    output_ = fresh_folder("contract");
    protocol_ = parse_protocol(short_pulse_protocol(), "contract");
    StudyOptions options;
    options.output = output_;
    options.jobs = 2;
    options.quiet = true;
    exit_code_ = run_study(protocol_, "contract.json", options);
  }
  static void TearDownTestSuite() { fs::remove_all(output_); }
  static inline fs::path output_;
  static inline Protocol protocol_;
  static inline int exit_code_ = -1;
};

}  // namespace

TEST_F(StudyContract, RunsEveryCaseAndPassesTheGuard) {
  EXPECT_EQ(exit_code_, 0);
  const json summary = read_json_file(output_ / "summary.json");
  EXPECT_EQ(summary.at("schema_version"), 1);
  EXPECT_EQ(summary.at("protocol").at("name"), "contract");
  ASSERT_EQ(summary.at("cases").size(), 3u);
  for (const json& c : summary.at("cases")) {
    EXPECT_EQ(c.at("status"), "complete") << c.dump();
    for (const contract::QuantityInfo& q : contract::kQuantities) EXPECT_TRUE(c.at("quantities").contains(std::string(q.key))) << q.key;
    EXPECT_TRUE(c.at("severity").contains("tpg"));
    EXPECT_TRUE(c.at("quality").contains("energy_residual_max"));
  }
  ASSERT_EQ(summary.at("rankings").size(), 1u);
  const json& r = summary.at("rankings")[0];
  EXPECT_EQ(r.at("cases"), (json{"mild", "severe"}));
  EXPECT_TRUE(r.at("monotone").get<bool>());
  EXPECT_TRUE(summary.at("guard").at("passed").get<bool>());
  EXPECT_EQ(read_json_file(output_ / "protocol.json"), short_pulse_protocol());
}

// dissipation_with_stabilisation_cycle is the viscous dissipation plus the pressure
// stabilisation's and SUPG's: the energy_cycle terms of the same cycle, summed (to rounding). The
// time scheme's and the outlet's backflow terms stay out: recomputed from the case's files with
// those two columns of series.csv raised (this short run has them at 0), it does not move, while
// raising D_pstab moves it by the integral added.
TEST_F(StudyContract, TheDissipationWithStabilisationIsTheViscousPlusTheStabilisations) {
  for (const CaseSpec& spec : protocol_.cases) {
    SCOPED_TRACE(spec.name);
    const json indices = read_json_file(output_ / spec.name / "indices.json");
    const json& e = indices.at("energy_cycle");
    const auto quantity = [](const json& j, const char* key) { return j.at("quantities").at(key).at("value").get<double>(); };
    const double with = quantity(indices, "dissipation_with_stabilisation_cycle");
    const double sum = e.at("viscous").get<double>() + e.at("pstab").get<double>() + e.at("supg").get<double>();
    EXPECT_NEAR(with, sum, 1e-12 * sum);
    EXPECT_NEAR(quantity(indices, "dissipation_cycle"), e.at("viscous").get<double>(), 1e-12 * sum);
    if (spec.config.time.mode == TimeMode::steady) continue;  // its rates, at the one state

    const contract::CsvTable sections = contract::read_csv(output_ / spec.name / "sections.csv");
    const auto recomputed = [&](std::initializer_list<const char*> raised) {
      contract::CsvTable series = contract::read_csv(output_ / spec.name / "series.csv");
      for (const char* name : raised)
        for (std::size_t c = 0; c < series.names.size(); ++c)
          if (series.names[c] == name)
            for (double& v : series.columns[c]) v += 100.0;
      return compute_indices(spec.config, plan_sections(spec.config), sections, series, spec.config.time.t_end);
    };
    const json base = recomputed({});  // the last cycle alone
    const double once = quantity(base, "dissipation_with_stabilisation_cycle");
    const double span = base.at("last_cycle").at("end").get<double>() - base.at("last_cycle").at("begin").get<double>();
    EXPECT_NEAR(quantity(recomputed({"D_time", "D_backflow"}), "dissipation_with_stabilisation_cycle"), once, 1e-12 * once);
    EXPECT_NEAR(quantity(recomputed({"D_pstab"}), "dissipation_with_stabilisation_cycle"), once + 100.0 * span, 1e-9 * once);
    EXPECT_NEAR(quantity(recomputed({"D_supg"}), "dissipation_with_stabilisation_cycle"), once + 100.0 * span, 1e-9 * once);
  }
}

TEST_F(StudyContract, SummaryCsvHasTheDocumentedColumns) {
  std::vector<std::string> expected{"case", "grade", "status", "runtime_s"};
  for (const contract::QuantityInfo& q : contract::kQuantities) expected.emplace_back(q.key);
  for (const char* k : {"severity_tpg", "severity_eoa", "severity_dvi", "severity_eoa_ratio", "leakage_max", "energy_residual_max", "coupling_iterations_max",
                        "periodicity", "period_cycles", "averaged_cycles", "reason"})
    expected.emplace_back(k);
  EXPECT_EQ(header_of(output_ / "summary.csv"), expected);
  std::ifstream in(output_ / "summary.csv");
  std::string line;
  int rows = -1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 3);
}

TEST_F(StudyContract, EveryCaseFileReadsBackAsDocumented) {
  for (const CaseSpec& spec : protocol_.cases) {
    SCOPED_TRACE(spec.name);
    const fs::path folder = output_ / spec.name;
    const json case_json = read_json_file(folder / "case.json");
    EXPECT_EQ(case_json.at("schema_version"), 1);
    EXPECT_EQ(case_json.at("config"), spec.resolved);
    EXPECT_EQ(case_json.at("config_hash"), case_hash(spec.resolved));
    const json status = read_json_file(folder / "status.json");
    EXPECT_EQ(status.at("status"), "complete");
    EXPECT_GT(status.at("runtime_s").get<double>(), 0.0);
    // Where the time went: the phases are parts of the steps' time, which is part of the runtime.
    const json& phase = status.at("phase_s");
    const double steps = phase.at("steps").get<double>();
    EXPECT_GT(steps, 0.0);
    EXPECT_LE(steps, status.at("runtime_s").get<double>());
    double parts = 0;
    for (const char* k : {"assembly", "factorisation", "solve", "placement"}) {
      EXPECT_GE(phase.at(k).get<double>(), 0.0) << k;
      parts += phase.at(k).get<double>();
    }
    // a transient step's solves are timed; a steady valve case's single solve is only in "steps"
    if (spec.config.time.mode == TimeMode::transient) EXPECT_GT(phase.at("solve").get<double>(), 0.0);
    EXPECT_LE(parts, steps * 1.001 + 1e-3);  // timer granularity
    // What the linear solvers did: counts, consistent with one another.
    const json& solver = status.at("solver");
    for (const char* k : {"factorisations", "direct_solves", "krylov_solves", "krylov_iterations", "krylov_fallbacks",
                          "column_solves", "monolithic_prepares"})
      EXPECT_GE(solver.at(k).get<long>(), 0) << k;
    EXPECT_GE(solver.at("krylov_iterations").get<long>(), solver.at("krylov_solves").get<long>());
    EXPECT_LE(solver.at("krylov_fallbacks").get<long>(), solver.at("factorisations").get<long>());
    if (spec.config.time.mode == TimeMode::transient) {
      // one solve or more per step: GMRES, or a direct solve right after a factorisation (the
      // adaptive solve's monolithic steps); its bordered steps build the Schur complement
      const long solves = solver.at("krylov_solves").get<long>() + solver.at("direct_solves").get<long>();
      EXPECT_GE(solves, status.at("steps").get<long>());
      EXPECT_LE(solver.at("direct_solves").get<long>(), solver.at("factorisations").get<long>());
      EXPECT_LE(solver.at("monolithic_prepares").get<long>(), solves);
      EXPECT_GE(solver.at("factorisations").get<long>(), 1);
      EXPECT_GT(solver.at("column_solves").get<long>(), 0);
    }
    EXPECT_FALSE(fs::exists(folder / "checkpoint.bin"));  // removed once complete

    const contract::CsvTable series = contract::read_csv(folder / "series.csv");
    // The columns of docs/results.md "series.csv", in order.
    const std::vector<std::string> columns{"step", "t", "p_in", "theta", "omega", "tip_y", "contact", "Q_in", "Q_out",
                                           "Q_valve", "E_k", "E_s", "dEk_dt", "dEs_dt", "dEh_dt", "dEsh_dt", "P_in", "P_out",
                                           "P_visc",
                                           "P_valve", "D_time", "D_pstab", "D_pstab_cut_minus", "D_pstab_cut_plus", "D_supg", "D_backflow", "D_struct",
                                           "P_clamp", "P_num", "leakage", "moment", "F_x", "F_y",
                                           "coupling_iterations", "multiplier_condition"};
    EXPECT_EQ(series.names, columns);
    const bool steady = spec.config.time.mode == TimeMode::steady;
    EXPECT_EQ(series.rows(), steady ? 2u : 200u);

    const contract::CsvTable sections = contract::read_csv(folder / "sections.csv");
    EXPECT_EQ(sections.names, (std::vector<std::string>{"step", "t", "x", "Q", "p_mean", "u_max", "a_jet", "energy_flux"}));
    const SectionPlan plan = plan_sections(spec.config);
    // The last cycle: steps 100..200 (101 steps) of every section; the steady state twice.
    EXPECT_EQ(sections.rows(), plan.x.size() * (steady ? 2u : 101u));
    for (std::size_t k = 0; k < plan.x.size(); ++k) EXPECT_EQ(sections.column("x")[k], plan.x[k]);

    const contract::CsvTable axis = contract::read_csv(folder / "axis.csv");
    EXPECT_EQ(axis.names, (std::vector<std::string>{"step", "t", "x", "ux", "p", "p_total"}));
    EXPECT_GT(axis.rows(), 0u);
    const contract::CsvTable profiles = contract::read_csv(folder / "profiles.csv");
    EXPECT_EQ(profiles.names, (std::vector<std::string>{"x", "t", "y", "ux", "uy", "p"}));
    // Three mirrored profiles of n points (2 n - 1 rows each), 4 samples per cell of h.
    const std::size_t n = (profiles.rows() / 3 + 1) / 2;
    EXPECT_EQ(profiles.rows(), 3 * (2 * n - 1));
    EXPECT_EQ(static_cast<long>(n), std::lround(4.0 / spec.config.mesh.h) + 1);
    EXPECT_EQ(profiles.column("y").front(), -profiles.column("y")[2 * (n - 1)]);

    const json indices = read_json_file(folder / "indices.json");
    EXPECT_EQ(indices.at("case"), spec.name);
    for (const contract::QuantityInfo& q : contract::kQuantities) {
      const json& entry = indices.at("quantities").at(std::string(q.key));
      EXPECT_EQ(entry.at("unit"), std::string(q.unit)) << q.key;
      EXPECT_TRUE(entry.contains("clinical") && entry.contains("minus") && entry.contains("plus")) << q.key;
    }
    for (const char* k : {"inlet", "outlet", "viscous", "valve", "time", "pstab", "supg", "backflow", "structure",
                          "clamp", "kinetic_change", "structure_change", "history", "structure_history", "residual"})
      EXPECT_TRUE(indices.at("energy_cycle").contains(k)) << k;
    // The energy identity closes over the cycle (P_num integrates to round-off).
    const json& e = indices.at("energy_cycle");
    EXPECT_LT(std::abs(e.at("residual").get<double>()), 1e-8 * e.at("inlet").get<double>());
    EXPECT_GT(indices.at("quantities").at("el_true").at("value").get<double>(), 0.0);

    // Every dataset of the .pvd exists.
    const std::string pvd = read_text(folder / "fields.pvd");
    std::size_t at = 0;
    int datasets = 0;
    while ((at = pvd.find("file=\"", at)) != std::string::npos) {
      at += 6;
      const std::string file = pvd.substr(at, pvd.find('"', at) - at);
      EXPECT_TRUE(fs::exists(folder / file)) << file;
      ++datasets;
    }
    EXPECT_GE(datasets, 2);
  }
}

TEST_F(StudyContract, ARerunSkipsCompleteCasesAndReproducesTheNumbers) {
  const std::string before = read_text(output_ / "mild" / "series.csv");
  const json summary_before = read_json_file(output_ / "summary.json");
  StudyOptions options;
  options.output = output_;
  options.jobs = 2;
  options.quiet = true;
  options.report = false;
  EXPECT_EQ(run_study(protocol_, "contract.json", options), 0);
  EXPECT_EQ(read_text(output_ / "mild" / "series.csv"), before);
  json a = summary_before, b = read_json_file(output_ / "summary.json");
  a.erase("run");
  b.erase("run");
  EXPECT_EQ(a, b);
}

TEST(StudyResume, AKilledCaseResumesFromItsCheckpointBitIdentically) {
  const Protocol protocol = parse_protocol(short_pulse_protocol(), "contract");
  // severe: θ_block 88° (the stop is reached near step 70), checkpoints every 37 steps.
  const CaseSpec& spec = protocol.cases[1];
  const fs::path reference = fresh_folder("reference"), killed = fresh_folder("killed");
  ASSERT_TRUE(run_case({spec, reference}).complete);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    run_case({spec, killed});
    _exit(0);
  }
  // Kill it as soon as the first checkpoint is there (step 37, a step that is not a fluid
  // refactorisation step: those are 1, 11, 21, ...).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(killed / "checkpoint.bin") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(fs::exists(killed / "checkpoint.bin"));
  ASSERT_TRUE(WIFSIGNALED(status)) << "the case finished before it could be killed";
  EXPECT_EQ(read_json_file(killed / "status.json").at("status"), "running");
  EXPECT_FALSE(fs::exists(killed / "series.csv"));  // only series.csv.partial: never trusted

  const CaseOutcome resumed = run_case({spec, killed});
  ASSERT_TRUE(resumed.complete) << resumed.reason;
  EXPECT_TRUE(resumed.resumed);
  for (const char* file : {"series.csv", "sections.csv", "axis.csv", "profiles.csv", "indices.json", "fields.pvd"})
    EXPECT_EQ(read_text(killed / file), read_text(reference / file)) << file;
  if (!HasFailure()) fs::remove_all(reference), fs::remove_all(killed);
}

TEST(StudyLimits, AWallTimeLimitFailsTheCaseWithItsReason) {
  json protocol = short_pulse_protocol();
  protocol["cases"] = json::array({protocol["cases"][0]});
  protocol["cases"][0]["limits"] = {{"wall_time_s", 0.5}};
  protocol["cases"][0]["time"] = {{"cycles", 50}};
  protocol.erase("checks");
  const Protocol p = parse_protocol(protocol, "limits");
  const CaseSpec& spec = p.cases[0];
  const fs::path folder = fresh_folder("limit");
  const CaseOutcome outcome = run_case({spec, folder});
  EXPECT_FALSE(outcome.complete);
  EXPECT_NE(outcome.reason.find("limits.wall_time_s"), std::string::npos) << outcome.reason;
  const json status = read_json_file(folder / "status.json");
  EXPECT_EQ(status.at("status"), "failed");
  EXPECT_EQ(status.at("reason"), outcome.reason);
  if (!HasFailure()) fs::remove_all(folder);
}

namespace {

// The short pulse's severe case alone, with these time keys and no checks.
Protocol severe_case_with_time(const json& time, const std::string& name) {
  json protocol = short_pulse_protocol();
  protocol["cases"] = json::array({protocol["cases"][1]});
  protocol["cases"][0]["time"] = time;
  protocol.erase("checks");
  return parse_protocol(protocol, name);
}

}  // namespace

// time.average_cycles: the case's indices are the mean of its last cycles' (study/cycle_period.hpp),
// here of cycles 2 and 3 of the short pulse, computed from the case's files one cycle at a time.
TEST(StudyPeriodicity, AveragedCyclesGiveTheMeanOfTheirIndices) {
  const Protocol p = severe_case_with_time({{"cycles", 3}, {"average_cycles", 2}}, "averaged");
  const CaseSpec& spec = p.cases[0];
  const fs::path folder = fresh_folder("averaged");
  const CaseOutcome outcome = run_case({spec, folder});
  ASSERT_TRUE(outcome.complete) << outcome.reason;
  const json indices = read_json_file(folder / "indices.json");
  const contract::CsvTable sections = contract::read_csv(folder / "sections.csv");
  const contract::CsvTable series = contract::read_csv(folder / "series.csv");
  const SectionPlan plan = plan_sections(spec.config);
  const json second = compute_indices(spec.config, plan, sections, series, 0.2);
  const json third = compute_indices(spec.config, plan, sections, series, 0.3);
  EXPECT_EQ(indices.at("quality").at("averaged_cycles"), 2);
  EXPECT_NEAR(indices.at("last_cycle").at("begin").get<double>(), 0.1, 1e-9);
  for (const std::string& key : periodicity_quantities()) {
    SCOPED_TRACE(key);
    const double a = second.at("quantities").at(key).at("value").get<double>();
    const double b = third.at("quantities").at(key).at("value").get<double>();
    EXPECT_NEAR(indices.at("quantities").at(key).at("value").get<double>(), 0.5 * (a + b), 1e-12 * std::abs(a + b));
    EXPECT_EQ(indices.at("quantities").at(key).at("cycles"), json::array({a, b}));
  }
  // `study cycles`: one row per recorded cycle (2 and 3: the first is not recorded), the same values.
  std::istringstream table(cycle_table_csv(folder));
  std::string header, row;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("cycle,t_end [s],el_true,", 0), 0u) << header;
  std::vector<std::string> rows;
  while (std::getline(table, row)) rows.push_back(row);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].rfind("2,0.2", 0), 0u) << rows[0];
  const double el_true_2 = std::stod(rows[0].substr(rows[0].find(',', rows[0].find(',') + 1) + 1));
  EXPECT_DOUBLE_EQ(el_true_2, second.at("quantities").at("el_true").at("value").get<double>());
  EXPECT_THROW(cycle_table_csv(folder / "nothing"), std::runtime_error);
  // A configuration asking for a section the run did not record is an error naming it, not an
  // empty table.
  json case_json = read_json_file(folder / "case.json");
  case_json["config"]["sections"]["doppler_x"] = 3.4321;
  write_json_atomically(folder / "case.json", case_json);
  try {
    cycle_table_csv(folder);
    ADD_FAILURE() << "a doppler_x the run did not record gave a table";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cycle 2: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x = 3.4321"), std::string::npos) << e.what();
  }
  fs::remove_all(folder);
}

// time.periodicity: the run ends at the first cycle k >= min_cycles whose compared indices differ
// from cycle k - 1's by at most the tolerance, or after time.cycles. Checked on the files: every
// earlier cycle j (min_cycles <= j < k) changed by more than the tolerance, cycle k by at most it
// (a loose tolerance: the flow from rest settles within 4 cycles of the short pulse); a tolerance
// no run meets runs all cycles. indices.json reports the cycles, the change reached and the
// period found (tests/unit/study/test_cycle_period.cpp: the period of two cycles).
TEST(StudyPeriodicity, ACaseStopsAtTheFirstCycleThatAgreesWithTheOneBefore) {
  for (const double tolerance : {0.5, 1e-12}) {
    const Protocol p = severe_case_with_time({{"cycles", 4}, {"periodicity", tolerance}, {"min_cycles", 2}}, "periodic");
    const CaseSpec& spec = p.cases[0];
    const fs::path folder = fresh_folder("periodic");
    const CaseOutcome outcome = run_case({spec, folder});
    ASSERT_TRUE(outcome.complete) << outcome.reason;
    const json indices = read_json_file(folder / "indices.json");
    const long cycles = indices.at("cycles").get<long>();
    const double change = indices.at("quality").at("cycle_change").get<double>();
    SCOPED_TRACE("tolerance " + std::to_string(tolerance) + ": " + std::to_string(cycles) + " cycles, change " +
                 std::to_string(change));
    const contract::CsvTable sections = contract::read_csv(folder / "sections.csv");
    const contract::CsvTable series = contract::read_csv(folder / "series.csv");
    EXPECT_EQ(series.rows(), static_cast<std::size_t>(100 * cycles));
    const SectionPlan plan = plan_sections(spec.config);
    for (long j = 2; j < cycles; ++j) {
      const double earlier = cycle_change(compute_indices(spec.config, plan, sections, series, 0.1 * (j - 1)),
                                          compute_indices(spec.config, plan, sections, series, 0.1 * j));
      EXPECT_GT(earlier, tolerance) << "cycle " << j << " already agreed with the one before";
    }
    // With at most four cycles a period of two can only be found at the fourth: the loose tolerance
    // settles with period 1 before, the strict one with neither.
    EXPECT_EQ(indices.at("quality").at("periodic").get<bool>(), change <= tolerance);
    EXPECT_EQ(indices.at("quality").at("period_cycles"), change <= tolerance ? json(1) : json(nullptr));
    EXPECT_EQ(indices.at("quality").at("cycle_change_two_apart").is_number(), cycles >= 4);
    if (tolerance == 0.5) {
      EXPECT_LT(cycles, 4);
      EXPECT_LE(change, tolerance);
    } else {
      EXPECT_EQ(cycles, 4);
    }
    EXPECT_NEAR(indices.at("last_cycle").at("end").get<double>(), 0.1 * cycles, 1e-9);
    // A stop before the snapshot times (those of the last of the `cycles` cycles) leaves an
    // empty fields.pvd, so the case is complete: a rerun skips it, the report reads it.
    EXPECT_TRUE(fs::exists(folder / "fields.pvd"));
    EXPECT_TRUE(case_is_complete({spec, folder}));
    fs::remove_all(folder);
  }
}
