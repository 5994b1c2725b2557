#pragma once
// A small but complete synthetic study folder written exactly as docs/results.md ("The study",
// schema_version 1) specifies, so that the reports are tested without running the solver:
// protocol.json, summary.json/csv, and per case case.json, status.json, series.csv,
// sections.csv, profiles.csv, axis.csv, indices.json, fields.pvd + fields_<step>.vtu +
// surface_<step>.vtp (written with the engine's own writers on a coarse half channel).
//
// Three complete cases (grades 10, 20, 45: the paper's opening stops) and one failed case.
// Fields are analytic: pressure linear in x, p = p_ref (1 - x/6) (so a test knows the colour of
// every pixel), velocity a plane Poiseuille profile u = (U (1 - y^2), 0), vorticity its curl
// 2 U y. The protocol description contains "<script>alert(1)</script>" for the escaping test.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/io/vtk_writer.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "contract/atomic_file.hpp"
#include "contract/records.hpp"

namespace test_support {

struct SyntheticCase {
  std::string name;
  double grade;  // opening stop θ_block [deg]
  bool failed = false;
};

struct SyntheticStudy {
  std::filesystem::path dir;
  std::vector<SyntheticCase> cases;
  double p_ref = 500.0;   // pressure scale of the linear field [dyn/cm^2]
  double u_ref = 30.0;    // centreline velocity of the Poiseuille field [cm/s]
  std::vector<double> snapshot_times{2.65, 2.67, 3.05};
  std::string description = "Synthetic study <script>alert(1)</script> & \"quotes\" for the report tests";
};

namespace synthetic_detail {

inline void write_json(const std::filesystem::path& file, const nlohmann::json& j) {
  contract::write_file_atomically(file, j.dump(2) + "\n");
}

inline double p_in(double t) {  // SPEC §1 pulse, p0 = 500, period 0.8
  const double p0 = 500, tau = std::fmod(t, 0.8);
  if (tau < 0.3) return p0;
  if (tau < 0.4) return p0 - 2 * p0 * (tau - 0.3) / 0.1;
  if (tau < 0.7) return -p0;
  return -p0 + 2 * p0 * (tau - 0.7) / 0.1;
}

// Leaflet angle [deg] over time: opens to the stop during the positive plateau, closes after.
inline double theta(double t, double block) {
  const double tau = std::fmod(t, 0.8);
  if (tau < 0.1) return 90 - (90 - block) * tau / 0.1;
  if (tau < 0.35) return block;
  if (tau < 0.5) return block + (90 - block) * (tau - 0.35) / 0.15;
  return 90;
}

}  // namespace synthetic_detail

// The case values of one quantity key for a grade (index s = 0, 1, 2 of the severity).
inline double synthetic_quantity(const std::string& key, double grade) {
  const double s = grade / 45.0;  // 0.22, 0.44, 1
  if (key == "el_true") return 20 + 120 * s * s;
  if (key == "dissipation_cycle") return 300 + 500 * s;
  if (key == "dissipation_with_stabilisation_cycle") return 400 + 600 * s;
  if (key == "tpg_catheter_mean") return 60 + 200 * s;
  if (key == "tpg_catheter_peak") return 90 + 260 * s;
  if (key == "tpg_net_mean") return 25 + 110 * s;
  if (key == "tpg_net_peak") return 40 + 150 * s;
  if (key == "tpg_doppler_mean") return 50 + 190 * s;
  if (key == "tpg_doppler_peak") return 80 + 240 * s;
  if (key == "tpg_simplified_mean") return 300 - 40 * std::abs(s - 0.44);  // not monotone (a finding)
  if (key == "tpg_simplified_peak") return 380 + 60 * s;
  if (key == "eoa_doppler") return 1.6 - 0.8 * s;
  if (key == "eoa_gorlin_vc") return 1.5 - 0.7 * s;
  if (key == "eoa_gorlin_net") return 1.8 - 0.6 * s;
  if (key == "eoa_true_jet") return 1.55 - 0.75 * s;
  if (key == "el_garcia") return 18 + 100 * s;
  if (key == "el_garcia_true_jet") return 19 + 110 * s;
  if (key == "elco") return 3.0 - 2.0 * s;
  if (key == "pressure_recovery") return 35 + 90 * s;
  if (key == "pressure_recovery_theory") return 30 + 80 * s;
  if (key == "v_vc_peak") return 20 + 15 * s;
  if (key == "v_v_peak") return 12 - 2 * s;
  if (key == "vc_x") return 2.9 + 0.3 * s;
  if (key == "forward_volume") return 200 - 80 * s;
  if (key == "backward_volume") return 20 + 5 * s;
  if (key == "regurgitant_fraction") return (20 + 5 * s) / (200 - 80 * s);
  if (key == "ejection_flow_mean") return 400 - 150 * s;
  return std::nan("");
}

inline const std::vector<std::pair<std::string, std::pair<std::string, std::string>>>& synthetic_keys() {
  // key -> (simulation unit, clinical unit)
  static const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> keys{
      {"el_true", {"dyn/cm^2", "mmHg"}},           {"dissipation_cycle", {"erg/cm", ""}},
      {"dissipation_with_stabilisation_cycle", {"erg/cm", ""}},
      {"tpg_catheter_mean", {"dyn/cm^2", "mmHg"}}, {"tpg_catheter_peak", {"dyn/cm^2", "mmHg"}},
      {"tpg_net_mean", {"dyn/cm^2", "mmHg"}},      {"tpg_net_peak", {"dyn/cm^2", "mmHg"}},
      {"tpg_doppler_mean", {"dyn/cm^2", "mmHg"}},  {"tpg_doppler_peak", {"dyn/cm^2", "mmHg"}},
      {"tpg_simplified_mean", {"dyn/cm^2", "mmHg"}}, {"tpg_simplified_peak", {"dyn/cm^2", "mmHg"}},
      {"eoa_doppler", {"cm", "cm^2"}},             {"eoa_gorlin_vc", {"cm", "cm^2"}},
      {"eoa_gorlin_net", {"cm", "cm^2"}},          {"eoa_true_jet", {"cm", "cm^2"}},
      {"el_garcia", {"dyn/cm^2", "mmHg"}},         {"el_garcia_true_jet", {"dyn/cm^2", "mmHg"}},
      {"elco", {"cm", "cm^2"}},                    {"pressure_recovery", {"dyn/cm^2", "mmHg"}},
      {"pressure_recovery_theory", {"dyn/cm^2", "mmHg"}}, {"v_vc_peak", {"cm/s", "m/s"}},
      {"v_v_peak", {"cm/s", "m/s"}},               {"vc_x", {"cm", ""}},
      {"forward_volume", {"cm^2", ""}},            {"backward_volume", {"cm^2", ""}},
      {"regurgitant_fraction", {"1", ""}},         {"ejection_flow_mean", {"cm^2/s", ""}}};
  return keys;
}

inline double synthetic_clinical(const std::string& key, double value, const std::string& clinical_unit) {
  if (clinical_unit == "mmHg") return value / 1333.22;
  if (clinical_unit == "m/s") return value / 100.0;
  if (clinical_unit == "cm^2") return value / 2.0 * 4.9087;  // area fraction x nominal aortic area
  (void)key;
  return std::nan("");
}

// Size of the synthetic study: the default is small (tests); {1/32, 4000} is the size of the
// default study (h = 1/32, dt = 1e-3 over t in [0, 4]) for timing the report.
struct SyntheticSize {
  double h = 1.0 / 8.0;  // mesh size of the snapshots
  int steps = 400;       // series.csv records over t in [0, 4]
};

// Writes the whole folder; returns the description of what was written.
inline SyntheticStudy write_synthetic_study(const std::filesystem::path& dir, const SyntheticSize& size = {}) {
  namespace fs = std::filesystem;
  using nlohmann::json;
  using namespace synthetic_detail;
  SyntheticStudy study;
  study.dir = dir;
  study.cases = {{"block_10", 10}, {"block_20", 20}, {"block_45", 45}, {"block_60", 60, true}};
  fs::create_directories(dir);
  const std::string severity_reason =
      "gradients below 0.4 mmHg: clinical thresholds (mmHg, cm^2) do not apply at this scale (SPEC §4)";

  json protocol = {{"schema_version", 1},
                   {"name", "synthetic_grades"},
                   {"description", study.description},
                   {"cases", json::array()}};
  for (const auto& c : study.cases) protocol["cases"].push_back({{"name", c.name}, {"valve", {{"theta_block", c.grade}}}});
  write_json(dir / "protocol.json", protocol);

  engine::ChannelMeshParams mp;
  mp.h = size.h;
  const engine::Mesh mesh = engine::make_half_channel(mp);
  const int nv = mesh.num_vertices();
  const double dt = 4.0 / size.steps;

  json summary_cases = json::array();
  std::vector<std::string> complete;
  std::vector<double> complete_grades;
  for (const auto& c : study.cases) {
    const fs::path cd = dir / c.name;
    fs::create_directories(cd);
    const double s = c.grade / 45.0;
    json case_json = {{"schema_version", 1}, {"name", c.name}, {"grade", c.grade}, {"code_version", "0.1.0-synthetic"},
                      {"config_hash", "0123456789abcdef"},
                      {"config", {{"geometry", {{"length", 6}}}, {"mesh", {{"h", size.h}}}, {"fluid", {{"rho", 1}, {"eta", 0.03}}},
                                  {"inlet", {{"p0", 500}}}, {"valve", {{"theta_block", c.grade}}}, {"coupling", json::object()},
                                  {"time", {{"dt", dt}, {"cycles", 5}}}, {"sections", json::object()},
                                  {"output", {{"snapshots", study.snapshot_times}}}, {"limits", json::object()}}}};
    write_json(cd / "case.json", case_json);
    json status = {{"schema_version", 1}, {"status", c.failed ? "failed" : "complete"},
                   {"reason", c.failed ? "coupling did not converge at t = 1.234 s (50 iterations, residual 3.1e-02) <b>" : ""},
                   {"runtime_s", c.failed ? 12.5 : 60.0 + c.grade}, {"steps", c.failed ? 123 : size.steps},
                   {"config_hash", "0123456789abcdef"}, {"code_version", "0.1.0-synthetic"}};
    write_json(cd / "status.json", status);
    if (c.failed) {
      summary_cases.push_back({{"name", c.name}, {"grade", c.grade}, {"status", "failed"}, {"reason", status["reason"]},
                               {"runtime_s", 12.5}, {"directory", c.name}});
      continue;
    }
    complete.push_back(c.name);
    complete_grades.push_back(c.grade);

    // series.csv: the valve series (contract::StepRecord), size.steps records over t in [0, 4].
    {
      contract::CsvWriter w(cd / "series.csv", contract::columns_of<contract::StepRecord>());
      for (int n = 1; n <= size.steps; ++n) {
        const double t = n * dt;
        const double th = theta(t, c.grade);
        const double q = 300 * (1 - 0.5 * s) * std::sin(2 * std::numbers::pi * t / 0.8);
        contract::StepRecord r;
        r.step = n;
        r.t = t;
        r.p_in = p_in(t);
        r.theta = th;
        r.omega = 0.0;
        r.tip_y = 1 - 0.8 * std::sin(th * std::numbers::pi / 180);
        r.contact = th <= c.grade ? 1 : (th >= 90 ? 2 : 0);
        r.Q_in = r.Q_out = r.Q_valve = q;
        r.E_k = 10 + q * q * 1e-4;
        r.E_s = 0.01;
        r.P_in = p_in(t) * q * 0.01;
        r.P_visc = (200 + 600 * s) * std::pow(std::sin(std::numbers::pi * t / 0.8), 2);
        r.P_valve = 400 * s * std::sin(2 * std::numbers::pi * t / 0.8) * std::exp(-std::fmod(t, 0.8) * 5);
        r.D_time = 5;
        r.D_pstab = 30;
        r.D_supg = 1;
        r.D_struct = 0.1;
        r.P_num = 1e-12;
        r.leakage = 0.3;
        r.moment = 1.0;
        r.F_x = 2.0;
        r.F_y = 0.1;
        r.coupling_iterations = 3;
        r.multiplier_condition = 2.0;
        w.append(contract::row_of(r));
      }
      w.commit();
    }
    // sections.csv (a few steps of the last two cycles) and profiles.csv.
    {
      contract::CsvWriter w(cd / "sections.csv", contract::columns_of<contract::SectionRecord>());
      for (int n = size.steps * 6 / 10; n <= size.steps; n += size.steps / 10)
        for (double x : {1.0, 2.5, 3.0, 3.5, 5.0}) {
          const std::vector<double> row{static_cast<double>(n), n * dt, x, 400.0, 500 * (1 - x / 6), 30.0, 1.2 - 0.1 * x, 1e4};
          w.append(row);
        }
      w.commit();
    }
    {
      contract::CsvWriter w(cd / "profiles.csv", contract::columns_of<contract::ProfileRecord>());
      for (double x : {1.0, 2.9 + 0.3 * s, 5.0})
        for (int j = 0; j <= 16; ++j) {
          const double y = -1 + j / 8.0;
          const std::vector<double> row{x, 3.45, y, study.u_ref * (1 - y * y), 0.0, study.p_ref * (1 - x / 6)};
          w.append(row);
        }
      w.commit();
    }
    // axis.csv: at each snapshot, the axis sampled every h/2 = 1/16.
    std::vector<int> steps;
    for (double ts : study.snapshot_times) steps.push_back(static_cast<int>(std::lround(ts / dt)));
    {
      contract::CsvWriter w(cd / "axis.csv", contract::columns_of<contract::AxisRecord>());
      const int samples = static_cast<int>(std::lround(6.0 / (size.h / 2)));
      for (std::size_t k = 0; k < steps.size(); ++k)
        for (int i = 0; i <= samples; ++i) {
          const double x = 6.0 * i / samples;
          const double jet = std::exp(-std::pow((x - 3.0) / 0.8, 2));
          const double ux = 10 + 25 * (1 + s) * jet * (x > 2 ? 1 : 0.3);
          const double p = 300 * (1 - x / 6) - 150 * (1 + s) * jet * (x > 2 ? 1 : 0.3);
          const std::vector<double> row{static_cast<double>(steps[k]), study.snapshot_times[k], x, ux, p, p + 0.5 * ux * ux};
          w.append(row);
        }
      w.commit();
    }
    // Fields: fluid VTU + leaflet VTP per snapshot, listed in fields.pvd.
    {
      engine::PvdCollection pvd(cd / "fields.pvd");
      for (std::size_t k = 0; k < steps.size(); ++k) {
        std::vector<double> velocity(3 * nv), pressure(nv), vorticity(nv);
        for (int i = 0; i < nv; ++i) {
          const double x = mesh.vertices[i].x(), y = mesh.vertices[i].y();
          velocity[3 * i] = study.u_ref * (1 - y * y);
          pressure[i] = study.p_ref * (1 - x / 6);
          vorticity[i] = 2 * study.u_ref * y;
        }
        char step_name[32];
        std::snprintf(step_name, sizeof step_name, "%06d", steps[k]);
        const fs::path vtu = cd / ("fields_" + std::string(step_name) + ".vtu");
        const fs::path vtp = cd / ("surface_" + std::string(step_name) + ".vtp");
        engine::write_vtu(vtu, mesh, {{"velocity", 3, velocity}, {"pressure", 1, pressure}, {"vorticity", 1, vorticity}});
        const double th = c.grade * std::numbers::pi / 180;
        std::vector<engine::Point> pts;
        std::vector<double> lambda;
        for (int j = 0; j <= 6; ++j) {
          const double l = 0.8 * j / 6.0;
          pts.emplace_back(2 + l * std::cos(th), 1 - l * std::sin(th));
          lambda.insert(lambda.end(), {j == 0 ? 0.0 : 1.0, 0.0, 0.0});
        }
        engine::write_vtp_polyline(vtp, pts, false, {{"multiplier", 3, lambda}});
        pvd.add(study.snapshot_times[k], vtu.filename(), 0);
        pvd.add(study.snapshot_times[k], vtp.filename(), 1);
      }
    }
    // indices.json
    json quantities = json::object();
    json values = json::object(), clinical = json::object();
    for (const auto& [key, units] : synthetic_keys()) {
      const double v = synthetic_quantity(key, c.grade);
      const double cl = synthetic_clinical(key, v, units.second);
      const bool sectional = key.rfind("tpg_", 0) == 0 || key.rfind("eoa_", 0) == 0;
      quantities[key] = {{"value", v}, {"unit", units.first},
                         {"clinical", std::isfinite(cl) ? json(cl) : json(nullptr)}, {"clinical_unit", units.second},
                         {"minus", sectional ? json(v * 0.97) : json(nullptr)}, {"plus", sectional ? json(v * 1.02) : json(nullptr)}};
      values[key] = v;
      clinical[key] = std::isfinite(cl) ? json(cl) : json(nullptr);
    }
    json severity = {{"tpg", {{"class", "n/a"}, {"reason", severity_reason}}}, {"eoa", {{"class", "n/a"}, {"reason", severity_reason}}}};
    json warnings = json::array();
    if (c.grade == 10) warnings.push_back("not periodic: last-cycle change of theta 12% > 5% <tolerance>");
    json quality = {{"leakage_max", 0.3 + 0.1 * s}, {"energy_residual_max", 1e-11}, {"coupling_iterations_max", 7},
                    {"coupling_iterations_mean", 3.2}, {"multiplier_condition_max", 2.1},
                    {"periodicity", c.grade == 10 ? 0.12 : 0.01},
                    {"aorta_plateau", {{"ok", c.grade != 45}, {"message", c.grade != 45 ? "plateau reached at x = 4.5" : "aorta section before the pressure plateau"}}},
                    {"warnings", warnings}};
    json indices = {{"schema_version", 1}, {"case", c.name}, {"grade", c.grade},
                    {"last_cycle", {{"begin", 3.2}, {"end", 4.0}}}, {"ejection", {{"begin", 3.2}, {"end", 3.6}}},
                    {"peak_flow_time", 3.4},
                    {"sections", {{"ventricle_x", 1.0}, {"aorta_x", 5.0}, {"vena_contracta_x", 2.9 + 0.3 * s}, {"doppler_x", 2.9 + 0.3 * s}, {"valve_x", 2.0}}},
                    {"areas", {{"ventricle", 2.0}, {"aorta", 2.0}, {"nominal_aortic_diameter_cm", 2.5}}},
                    {"quantities", quantities},
                    {"dimensionless", {{"eoa_doppler_over_A_V", (1.6 - 0.8 * s) / 2}, {"tpg_over_dynamic", 1.1 + s}, {"el_over_tpg_net", 0.8}}},
                    {"severity", severity},
                    {"el_true_split", {{"kinetic_change", 1.0}, {"viscous", 15 + 100 * s * s}, {"valve", 3 + 10 * s}, {"numerical", 1 + 9 * s}, {"residual", 0.01}}},
                    {"energy_cycle", {{"inlet", 900 + 600 * s}, {"outlet", 100}, {"viscous", 300 + 500 * s}, {"valve", 40 * s}, {"time", 50},
                                      {"pstab", 120 + 50 * s}, {"supg", -5}, {"backflow", 8}, {"structure", 2 * s}, {"clamp", 3 * s},
                                      {"kinetic_change", 0.5}, {"structure_change", 0.0}, {"residual", 1e-9}}},
                    {"quality", quality}};
    write_json(cd / "indices.json", indices);
    summary_cases.push_back({{"name", c.name}, {"grade", c.grade}, {"status", "complete"}, {"reason", ""},
                             {"runtime_s", 60.0 + c.grade}, {"directory", c.name}, {"quantities", values},
                             {"clinical", clinical}, {"severity", severity}, {"quality", quality},
                             // error bars of two indices, as a companion run gives them (summary.json)
                             {"uncertainty", {{"el_true", 0.25 * c.grade}, {"eoa_doppler", 0.0625}}},
                             // and the mesh ladder of two companions (uncertainty.levels 3): one index
                             // converging at order 1, one oscillating
                             {"convergence",
                              {{"el_true", {{"h", {0.03125, 0.0625, 0.125}},
                                            {"values", {values["el_true"], 1.1 * values["el_true"].get<double>(),
                                                        1.3 * values["el_true"].get<double>()}},
                                            {"behaviour", "monotone"}, {"observed_order", 1.0},
                                            {"richardson", 0.9 * values["el_true"].get<double>()}, {"order_used", 1.0},
                                            {"safety_factor_used", 1.25}, {"uncertainty", 0.25 * c.grade}}},
                               {"elco", {{"h", {0.03125, 0.0625, 0.125}},
                                         {"values", {values["elco"], 1.2 * values["elco"].get<double>(),
                                                     1.1 * values["elco"].get<double>()}},
                                         {"behaviour", "oscillatory"}, {"observed_order", nullptr},
                                         {"richardson", nullptr}, {"order_used", 1.0}, {"safety_factor_used", 3.0},
                                         {"uncertainty", 0.6 * values["elco"].get<double>()}}}}}});
  }

  // Rankings over the complete cases (increasing with the grade unless stated).
  json rankings = json::array();
  std::vector<std::string> guard_broken;
  auto ranking = [&](const std::string& key, const std::string& expected, double spearman, std::vector<std::string> broken) {
    json vals = json::array();
    for (double g : complete_grades) vals.push_back(synthetic_quantity(key, g));
    rankings.push_back({{"quantity", key}, {"expected", expected}, {"tie_tolerance", 0.01}, {"cases", complete},
                        {"grades", complete_grades}, {"values", vals}, {"monotone", broken.empty()},
                        {"spearman_el_true", spearman}, {"broken", broken}});
  };
  ranking("el_true", "increasing", 1.0, {});
  ranking("tpg_catheter_mean", "increasing", 1.0, {});
  ranking("tpg_net_mean", "increasing", 1.0, {});
  ranking("tpg_doppler_mean", "increasing", 1.0, {});
  ranking("tpg_simplified_mean", "increasing", -0.5, {"block_20 > block_45"});
  ranking("eoa_doppler", "decreasing", -1.0, {});
  ranking("eoa_gorlin_vc", "decreasing", -1.0, {});
  ranking("el_garcia", "increasing", 1.0, {});
  rankings.push_back({{"quantity", "dissipation_cycle"}, {"expected", "increasing"}, {"tie_tolerance", 0.01},
                      {"cases", complete}, {"grades", complete_grades}, {"values", json::array()}, {"monotone", true},
                      {"spearman_el_true", nullptr}, {"broken", json::array()}});
  json summary = {{"schema_version", 1}, {"code_version", "0.1.0-synthetic"},
                  {"protocol", {{"name", "synthetic_grades"}, {"description", study.description}, {"file", "protocols/synthetic <grades>.json"}}},
                  {"cases", summary_cases}, {"rankings", rankings},
                  {"guard", {{"passed", false}, {"broken", {"tpg_simplified_mean: block_20 > block_45"}}}}};
  write_json(dir / "summary.json", summary);

  // summary.csv
  contract::write_file_atomically(dir / "summary.csv", [&](std::ostream& out) {
    out << "case,grade,status,runtime_s";
    for (const auto& [key, units] : synthetic_keys()) out << "," << key;
    out << ",severity_tpg,severity_eoa,leakage_max,energy_residual_max,coupling_iterations_max,periodicity,reason\n";
    for (const auto& c : study.cases) {
      out << c.name << "," << c.grade << "," << (c.failed ? "failed" : "complete") << "," << (c.failed ? 12.5 : 60 + c.grade);
      for (const auto& kv : synthetic_keys()) out << "," << (c.failed ? std::string("nan") : std::to_string(synthetic_quantity(kv.first, c.grade)));
      out << (c.failed ? ",,,nan,nan,nan,nan,\"coupling did not converge, see status.json\"\n" : ",n/a,n/a,0.3,1e-11,7,0.01,\n");
    }
  });
  return study;
}

}  // namespace test_support
