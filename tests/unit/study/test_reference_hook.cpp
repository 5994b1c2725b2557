// The study's body-fitted reference hook (reference.body_fitted, issue 10 part 2): the rule that
// limits it to fixed-leaflet cases driven by the inlet pressure in the straight channel, the
// mapping to the engine's BodyFittedCase, and one-case studies writing reference.json with the
// embedded method's gaps (steady; transient with reference_series.csv and the dissipation interval).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "contract/csv.hpp"
#include "contract/records.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "study/protocol.hpp"
#include "study/to_engine.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kProtocols = fs::path(AVS_TEST_DATA_DIR) / ".." / ".." / "protocols";

json fixed_leaflet_protocol() {
  std::ifstream in(kProtocols / "fixed_leaflet_stokes.json");
  return json::parse(in);
}

// The protocol error of a protocol the reader refuses ("" when it reads it).
std::string refusal(const json& protocol) {
  try {
    study::parse_protocol(protocol, "t");
  } catch (const study::ProtocolError& e) {
    return e.what();
  }
  return "";
}

// The study run on `protocol` in a fresh scratch folder <tmp>/<tag> (one worker, no report).
struct StudyRun {
  fs::path dir;
  std::string command;
  int status = -1;
};
StudyRun run_study(const json& protocol, const std::string& tag) {
  StudyRun run{fs::temp_directory_path() / tag, "", -1};
  fs::remove_all(run.dir);
  fs::create_directories(run.dir);
  std::ofstream(run.dir / "p.json") << protocol.dump(2);
  run.command = std::string(AVS_STUDY_EXE) + " " + (run.dir / "p.json").string() + " -o " + (run.dir / "out").string() +
                " -j 1 -q --no-report > " + (run.dir / "log.txt").string() + " 2>&1";
  run.status = std::system(run.command.c_str());
  return run;
}

TEST(ReferenceHook, MapsTheCaseAndRefusesSinusOrFlowDrivenCases) {
  json p = fixed_leaflet_protocol();
  p["base"]["reference"] = {{"body_fitted", true}, {"h", 0.0625}};
  // The paper's method (no pressure jump), whose gap at h = 1/16 validation.md gives; the
  // enriched default has a gap of its own (about -6 % in Q at this mesh).
  p["base"]["surface"] = {{"pressure_jump", "none"}};
  const study::Protocol protocol = study::parse_protocol(p, "t");
  ASSERT_EQ(protocol.cases.size(), 4u);
  const auto b = study::to_body_fitted_case(protocol.cases[3].config);
  EXPECT_DOUBLE_EQ(b.mesh.theta_deg, 90.0);
  EXPECT_DOUBLE_EQ(b.mesh.h, 0.0625);
  EXPECT_DOUBLE_EQ(b.mesh.hinge_x, 2.0);
  EXPECT_DOUBLE_EQ(b.mesh.leaflet_length, 0.8);
  EXPECT_DOUBLE_EQ(b.mesh.length, 6.0);
  EXPECT_DOUBLE_EQ(b.inlet_pressure, 500.0);
  EXPECT_DOUBLE_EQ(b.eta, 0.03);
  EXPECT_FALSE(b.convection);

  p["base"]["geometry"]["sinus"] = true;
  const std::string message = refusal(p);
  EXPECT_NE(message.find("reference.body_fitted"), std::string::npos) << message;

  // A transient case driven by a prescribed flow has no pressure for the reference to apply; a
  // transient constant inlet has no cycle to compare (its "cycle" would be the whole start).
  for (const json& inlet : {json{{"kind", "ejection_flow"}}, json{{"kind", "constant"}, {"pressure", 500.0}}}) {
    json transient = fixed_leaflet_protocol();
    transient["base"]["reference"] = {{"body_fitted", true}};
    transient["base"]["time"] = {{"mode", "transient"}, {"dt", 0.002}, {"cycles", 1}, {"t_end", 0.8}};
    transient["base"]["inlet"] = inlet;
    const std::string refused = refusal(transient);
    EXPECT_NE(refused.find("reference.body_fitted"), std::string::npos) << inlet.dump() << ": " << refused;
  }
  // The pulse is served, and mapped with the run's end; without it the mapping refuses.
  json pulse = fixed_leaflet_protocol();
  pulse["base"]["reference"] = {{"body_fitted", true}};
  pulse["base"]["fluid"] = {{"convection", true}};
  pulse["base"]["time"] = {{"mode", "transient"}, {"dt", 0.002}, {"cycles", 1}, {"integrator", "euler"}};
  pulse["base"]["inlet"] = {{"kind", "paper_pulse"}};
  const study::Protocol transient = study::parse_protocol(pulse, "t");
  const auto bt = study::to_body_fitted_case(transient.cases[0].config, 0.8);
  EXPECT_DOUBLE_EQ(bt.t_end, 0.8);
  EXPECT_DOUBLE_EQ(bt.dt, 0.002);
  EXPECT_EQ(bt.time_scheme, engine::TimeScheme::euler);
  EXPECT_TRUE(bt.semi_implicit);
  EXPECT_DOUBLE_EQ(bt.inlet_pressure_t(0.1), 500.0);
  EXPECT_DOUBLE_EQ(bt.inlet_pressure_t(0.5), -500.0);
  EXPECT_THROW(study::to_body_fitted_case(transient.cases[0].config), std::invalid_argument);
}

TEST(ReferenceHook, StudyWritesReferenceJson) {
  json p = fixed_leaflet_protocol();
  p["name"] = "reference_hook";
  p["base"]["mesh"]["h"] = 0.0625;
  p["base"]["reference"] = {{"body_fitted", true}, {"h", 0.0625}};
  // The paper's method (no pressure jump), whose gap at h = 1/16 validation.md gives; the
  // enriched default has a gap of its own (about -6 % in Q at this mesh).
  p["base"]["surface"] = {{"pressure_jump", "none"}};
  p["sweep"]["parameters"]["valve.fixed_deg"] = json::array({45});
  p.erase("checks");
  const StudyRun run = run_study(p, "avs_reference_hook");
  ASSERT_EQ(run.status, 0) << run.command;
  std::ifstream in(run.dir / "out" / "stokes_fixed_deg_45" / "reference.json");
  ASSERT_TRUE(in.good());
  const json r = json::parse(in);
  for (const char* q : {"Q", "P_visc", "F_x", "F_y", "M"}) {
    const double ref = r["body_fitted"][q], emb = r["embedded"][q], gap = r["gap"][q];
    EXPECT_NEAR(gap, (emb - ref) / std::abs(ref), 1e-12) << q;
  }
  // h = 1/16 both ways (validation.md): the body-fitted Q 448.29; the embedded Q 457.40 (+2.0 %)
  EXPECT_NEAR(r["body_fitted"]["Q"].get<double>(), 448.29, 0.01);
  EXPECT_NEAR(r["gap"]["Q"].get<double>(), 0.020, 0.002);
  EXPECT_GT(r["body_fitted"]["M"].get<double>(), 0);
  fs::remove_all(run.dir);
}

// A transient fixed-leaflet case under a (short, weak) paper pulse, two cycles at h = 1/8 both
// ways: reference_series.csv is the engine's body-fitted solution of that case, built here by hand
// (the pulse, dt, BDF2, the semi-implicit step: the mapping); reference.json's last-cycle
// quantities are those series' integrals, the embedded dissipation and its upper end are
// indices.json's dissipation_cycle and dissipation_with_stabilisation_cycle (two code paths), the
// gaps their relative differences. Tolerances: 1e-12 relative where the same numbers are summed in
// another order, 1e-9 for indices.json's own trapezoid over the same rows.
TEST(ReferenceHook, StudyWritesTheTransientReferenceAndItsSeries) {
  json p = fixed_leaflet_protocol();
  p["name"] = "reference_hook_transient";
  p.erase("sweep");
  p.erase("checks");
  p["base"]["mesh"]["h"] = 0.125;
  p["base"]["fluid"] = {{"convection", true}};
  p["base"]["inlet"] = {{"kind", "paper_pulse"}, {"p0", 50.0}, {"t1", 0.03}, {"t2", 0.04}, {"t3", 0.07}, {"t4", 0.08}};
  p["base"]["valve"]["fixed_deg"] = 45;
  p["base"]["time"] = {{"mode", "transient"}, {"dt", 0.002}, {"cycles", 2}};
  p["base"]["reference"] = {{"body_fitted", true}, {"h", 0.125}};
  p["cases"] = json::array({{{"name", "fixed45"}, {"grade", 1}}});
  const StudyRun run = run_study(p, "avs_reference_hook_transient");
  ASSERT_EQ(run.status, 0) << run.command;
  const fs::path folder = run.dir / "out" / "fixed45";
  const json r = json::parse(std::ifstream(folder / "reference.json"));
  const json indices = json::parse(std::ifstream(folder / "indices.json"));
  EXPECT_EQ(r["mode"], "transient");
  const json& cycle = r["last_cycle"];
  EXPECT_NEAR(cycle["begin"].get<double>(), 0.08, 1e-12);
  EXPECT_NEAR(cycle["end"].get<double>(), 0.16, 1e-12);
  EXPECT_NEAR(r["forward_phase"]["begin"].get<double>(), 0.08, 1e-12);
  EXPECT_NEAR(r["forward_phase"]["end"].get<double>(), 0.12, 1e-12);  // + t2

  // The reference, solved here with the case's data by hand.
  engine::bodyfitted::BodyFittedCase c;
  c.mesh.length = 6.0;
  c.mesh.height = 1.0;
  c.mesh.hinge_x = 2.0;
  c.mesh.leaflet_length = 0.8;
  c.mesh.theta_deg = 45.0;
  c.mesh.h = 0.125;
  c.convection = true;
  c.inlet_pressure_t = engine::PaperPulse{50.0, 0.03, 0.04, 0.07, 0.08};
  c.t_end = 0.16;
  c.dt = 0.002;
  c.time_scheme = engine::TimeScheme::bdf2;
  c.semi_implicit = true;
  const auto direct = engine::bodyfitted::solve_body_fitted_fixed_leaflet(c);
  using R = contract::ReferenceRecord;
  const contract::CsvTable series = contract::read_csv(folder / "reference_series.csv");
  ASSERT_EQ(series.rows(), direct.history.size());
  double q_scale = 0, m_scale = 0;
  for (const auto& l : direct.history) q_scale = std::max(q_scale, std::abs(l.Q)), m_scale = std::max(m_scale, std::abs(l.M));
  double dissipation = 0;
  for (std::size_t k = 0; k < series.rows(); ++k) {
    // 1e-9 of the largest value: the two processes' LU (BLAS) may sum in another order (measured
    // up to 6e-13 relative); a wrong pulse, dt or scheme moves them by 1e-3 or more.
    EXPECT_NEAR(contract::column(series, &R::Q)[k], direct.history[k].Q, 1e-9 * q_scale) << k;
    EXPECT_NEAR(contract::column(series, &R::M)[k], direct.history[k].M, 1e-9 * m_scale) << k;
    if (k > 0 && contract::column(series, &R::t)[k] > 0.08 + 1e-9)
      dissipation += 0.5 * (contract::column(series, &R::t)[k] - contract::column(series, &R::t)[k - 1]) *
                     (contract::column(series, &R::P_visc)[k] + contract::column(series, &R::P_visc)[k - 1]);
  }
  EXPECT_NEAR(cycle["body_fitted"]["dissipation"].get<double>(), dissipation, 1e-12 * dissipation);

  const double lower = cycle["dissipation_interval"]["lower"], upper = cycle["dissipation_interval"]["upper"];
  EXPECT_NEAR(lower, indices["quantities"]["dissipation_cycle"]["value"].get<double>(), 1e-9 * lower);
  EXPECT_NEAR(upper, indices["quantities"]["dissipation_with_stabilisation_cycle"]["value"].get<double>(), 1e-9 * upper);
  EXPECT_DOUBLE_EQ(cycle["embedded"]["dissipation"].get<double>(), lower);
  const double truth = cycle["body_fitted"]["dissipation"];
  EXPECT_EQ(cycle["dissipation_interval"]["contains"].get<bool>(), lower <= truth && truth <= upper);
  // The pressure's work on the embedded side is ∫ p_in Q_in from series.csv (not its P_in, which
  // counts the kinetic energy carried in).
  {
    const contract::CsvTable embedded = contract::read_csv(folder / "series.csv");
    using S = contract::StepRecord;
    const auto &t = contract::column(embedded, &S::t), &pin = contract::column(embedded, &S::p_in),
               &qin = contract::column(embedded, &S::Q_in);
    double work = 0;
    for (std::size_t k = 1; k < t.size(); ++k)
      if (t[k - 1] >= 0.08 - 1e-9) work += 0.5 * (t[k] - t[k - 1]) * (pin[k] * qin[k] + pin[k - 1] * qin[k - 1]);
    EXPECT_NEAR(cycle["embedded"]["pressure_work"].get<double>(), work, 1e-12 * std::abs(work) + 1e-12);
  }
  EXPECT_EQ(r["warnings"].size(), 2u);  // reference.h = 1/8: coarser than any measured converged (both windows)
  for (const json* w : {&cycle, &r["forward_phase"]})
    for (const char* q : {"Q_max", "forward_volume", "net_volume", "pressure_work", "dissipation", "F_x_mean",
                          "F_x_max", "M_mean", "M_max"}) {
      const double ref = (*w)["body_fitted"][q], emb = (*w)["embedded"][q];
      EXPECT_NEAR((*w)["gap"][q].get<double>(), (emb - ref) / std::abs(ref), 1e-12) << q;
    }
  // The pressure's work is p0 times the volume while p_in = p0 (the first 0.03 s of the phase)
  // and the ramp's after: between 0 and p0 times the forward phase's net volume.
  const json& forward = r["forward_phase"]["body_fitted"];
  EXPECT_GT(forward["pressure_work"].get<double>(), 0);
  EXPECT_LE(forward["pressure_work"].get<double>(), 50.0 * forward["net_volume"].get<double>() * (1 + 1e-12));
  EXPECT_GT(cycle["body_fitted"]["forward_volume"].get<double>(), 0);
  EXPECT_GT(cycle["body_fitted"]["M_max"].get<double>(), 0);
  fs::remove_all(run.dir);
}

}  // namespace
