// The vena-contracta rules of compute_indices (sections.vena_contracta and
// sections.vena_contracta_tolerance), on the files of one small real run (the short pulse of
// test_study_contract.cpp, its 84° case): the indices are recomputed from the same sections.csv
// and series.csv under each rule, so every difference is the rule's.
// - Without a tolerance the vena contracta is a candidate section and the indices are the run's.
// - With a tolerance the vena contracta sits between candidates and its waveforms are
//   interpolated (an index linear in them is the blend of the two candidates').
// - The envelope takes at every step the extremum over the candidates up to A: its peak jet
//   velocity is the largest of the candidates' (a maximum over time and sections in either
//   order), its catheter gradient is at least the section's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "contract/csv.hpp"
#include "study/case_indices.hpp"
#include "study/case_runner.hpp"
#include "study/json_io.hpp"
#include "study/protocol.hpp"
#include "study/section_plan.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace study;

namespace {

class VenaContractaRules : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const json protocol = json::parse(R"({
      "name": "vc_rules",
      "base": {
        "mesh": {"h": 0.0625},
        "inlet": {"kind": "paper_pulse", "t1": 0.04, "t2": 0.05, "t3": 0.09, "t4": 0.1},
        "time": {"dt": 0.001, "cycles": 2}
      },
      "cases": [{"name": "mild", "valve": {"block_deg": 84}}, {"name": "other", "valve": {"block_deg": 88}}]
    })");
    spec_ = parse_protocol(protocol, "vc_rules").cases[0];
    folder_ = fs::temp_directory_path() / ("avs_vc_rules_" + std::to_string(getpid()));
    fs::remove_all(folder_);
    outcome_ = run_case({spec_, folder_});
  }
  static void TearDownTestSuite() { fs::remove_all(folder_); }

  // The indices of the run's files with the sections configured as `change` says.
  static json indices_with(void (*change)(SectionsConfig&)) {
    CaseConfig config = spec_.config;
    change(config.sections);
    const contract::CsvTable sections = contract::read_csv(folder_ / "sections.csv");
    const contract::CsvTable series = contract::read_csv(folder_ / "series.csv");
    return compute_indices(config, plan_sections(config), sections, series, config.time.t_end);
  }
  static json indices_with(const CaseConfig& config) {
    const contract::CsvTable sections = contract::read_csv(folder_ / "sections.csv");
    const contract::CsvTable series = contract::read_csv(folder_ / "series.csv");
    return compute_indices(config, plan_sections(config), sections, series, config.time.t_end);
  }
  static double value(const json& indices, const char* key) {
    return indices.at("quantities").at(key).at("value").get<double>();
  }

  static inline CaseSpec spec_;
  static inline fs::path folder_;
  static inline CaseOutcome outcome_;
};

// Every quantity that reads the vena contracta's or the Doppler's waveforms.
constexpr const char* kVenaContractaQuantities[] = {"tpg_catheter_mean", "tpg_doppler_mean", "eoa_doppler", "eoa_true_jet",
                                                    "el_garcia",         "elco",             "v_vc_peak"};

}  // namespace

TEST_F(VenaContractaRules, WithoutToleranceTheIndicesAreTheRunsAndTheSectionIsACandidate) {
  ASSERT_TRUE(outcome_.complete) << outcome_.reason;
  const json stored = read_json_file(folder_ / "indices.json");
  const json recomputed = indices_with(+[](SectionsConfig&) {});
  for (const char* key : kVenaContractaQuantities) EXPECT_EQ(value(recomputed, key), value(stored, key)) << key;
  const SectionPlan plan = plan_sections(spec_.config);
  const double x = recomputed.at("sections").at("vena_contracta_x").get<double>();
  EXPECT_GE(find_section(plan, x), 0) << x;
}

// With a tolerance of 0.05 the vena contracta sits off the candidates (their spacing is 0.05 cm,
// and the jet area is not flat to 5 % over them), and its waveforms are interpolated between the
// two about it. Checked through an index linear in the Doppler's waveform: 1/eoa_doppler =
// VTI_VC / (A_V VTI_V). With the Doppler read at the two candidates one at a time
// (sections.doppler_x), the centroid's 1/eoa_doppler is theirs blended by the position, to
// round-off (1e-12 relative).
TEST_F(VenaContractaRules, WithAToleranceTheWaveformsAreInterpolatedBetweenCandidates) {
  ASSERT_TRUE(outcome_.complete) << outcome_.reason;
  const json wide = indices_with(+[](SectionsConfig& s) { s.vena_contracta_tolerance = 0.05; });
  const SectionPlan plan = plan_sections(spec_.config);
  const double x = wide.at("sections").at("vena_contracta_x").get<double>();
  ASSERT_LT(find_section(plan, x), 0) << x;
  EXPECT_GE(x, plan.open_tip_x);
  EXPECT_LE(x, spec_.config.sections.aorta_x);
  EXPECT_DOUBLE_EQ(value(wide, "vc_x"), x);
  std::size_t k = 0;
  while (plan.x[plan.candidates[k + 1]] < x) ++k;
  const double below = plan.x[plan.candidates[k]], above = plan.x[plan.candidates[k + 1]];
  const double theta = (x - below) / (above - below);
  ASSERT_GT(theta, 0.0);
  ASSERT_LT(theta, 1.0);
  const auto inverse_area_at = [&](double doppler_x) {
    CaseConfig config = spec_.config;
    config.sections.doppler_x = doppler_x;
    return 1.0 / value(indices_with(config), "eoa_doppler");
  };
  const double blended = (1.0 - theta) * inverse_area_at(below) + theta * inverse_area_at(above);
  EXPECT_NEAR(1.0 / value(wide, "eoa_doppler"), blended, 1e-12 * blended);
}

TEST_F(VenaContractaRules, TheEnvelopeTakesTheExtremumOverTheCandidatesAtEveryStep) {
  ASSERT_TRUE(outcome_.complete) << outcome_.reason;
  const json section = indices_with(+[](SectionsConfig&) {});
  const json envelope = indices_with(+[](SectionsConfig& s) { s.vena_contracta = VenaContractaKind::envelope; });
  // The largest peak velocity of the candidates up to A, each read as the Doppler's section.
  const SectionPlan plan = plan_sections(spec_.config);
  double fastest = -1.0;
  int counted = 0;
  for (int c : plan.candidates) {
    if (plan.x[c] > spec_.config.sections.aorta_x) continue;
    CaseConfig config = spec_.config;
    config.sections.doppler_x = plan.x[c];
    fastest = std::max(fastest, value(indices_with(config), "v_vc_peak"));
    ++counted;
  }
  EXPECT_GT(counted, 10);
  EXPECT_DOUBLE_EQ(value(envelope, "v_vc_peak"), fastest);
  // The lowest pressure at every step: the catheter gradient is at least the section's (the true
  // jet area has no such bound: the envelope skips the steps' non-positive areas).
  EXPECT_GE(value(envelope, "tpg_catheter_mean"), value(section, "tpg_catheter_mean"));
  // The envelope's Doppler sits at a candidate, where the peak velocity is highest at peak flow.
  EXPECT_GE(find_section(plan, envelope.at("sections").at("doppler_x").get<double>()), 0);
  // The flow and the truth do not depend on where the vena contracta is read.
  for (const char* key : {"el_true", "dissipation_cycle", "tpg_net_mean", "forward_volume"})
    EXPECT_EQ(value(envelope, key), value(section, key)) << key;
}
