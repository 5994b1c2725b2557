#include "study/reference_file.hpp"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "contract/records.hpp"
#include "engine/common/errors.hpp"
#include "indices/ejection.hpp"
#include "study/json_io.hpp"
#include "study/series_wave.hpp"
#include "study/to_engine.hpp"

namespace study {

namespace fs = std::filesystem;
using nlohmann::json;
using engine::bodyfitted::BodyFittedLoads;
using engine::bodyfitted::BodyFittedResult;

namespace {

constexpr const char* kMethod = "body-fitted: Gmsh slit mesh graded to the tip, P2/P1 Taylor-Hood, reaction loads";

// (embedded - reference) / |reference|; null where the reference vanishes.
json gap_of(double embedded, double reference) {
  return reference == 0 ? json(nullptr) : json((embedded - reference) / std::abs(reference));
}

json head(const CaseConfig& config, const BodyFittedResult& r, const char* mode) {
  return json{{"schema_version", 1}, {"method", kMethod},    {"mode", mode},
              {"h", config.reference.h}, {"vertices", r.vertices}, {"unknowns", r.unknowns}};
}

void write_steady(const fs::path& folder, const CaseConfig& config, const contract::CsvTable& series) {
  using S = contract::StepRecord;
  const BodyFittedResult r = engine::bodyfitted::solve_body_fitted_fixed_leaflet(to_body_fitted_case(config));
  const auto last = [&](auto member) { return contract::column(series, member).back(); };
  const std::vector<std::tuple<std::string, double, double>> rows{
      {"Q", r.loads.Q, last(&S::Q_in)},          {"P_visc", r.loads.P_visc, last(&S::P_visc)},
      {"F_x", r.loads.F_x, last(&S::F_x)},       {"F_y", r.loads.F_y, last(&S::F_y)},
      {"M", r.loads.M, last(&S::moment)}};
  json reference = json::object(), embedded = json::object(), gap = json::object();
  const double force = std::hypot(r.loads.F_x, r.loads.F_y);
  for (const auto& [name, ref, emb] : rows) {
    reference[name] = ref;
    embedded[name] = emb;
    // a component that vanishes (F_y of the 90° leaflet, 1e-7 of |F|) has no relative gap
    const bool vanishes = (name == "F_x" || name == "F_y") ? std::abs(ref) <= 1e-4 * force : ref == 0;
    gap[name] = vanishes ? json(nullptr) : gap_of(emb, ref);
  }
  json out = head(config, r, "steady");
  out["body_fitted"] = reference;
  out["embedded"] = embedded;
  out["gap"] = gap;
  write_json_atomically(folder / "reference.json", out);
}

// One solution's waveforms over a window [begin, end] (half channel).
struct Waves {
  indices::Waveform Q, P_visc, pressure_power, F_x, M, stabilisation;  // pressure_power: p_in Q; stabilisation: D_pstab + D_supg
};

// a(t) op b(t), sample by sample (two waveforms of one table: the same steps).
template <class Op>
indices::Waveform combined(indices::Waveform a, const indices::Waveform& b, Op op) {
  for (std::size_t k = 0; k < a.values.size(); ++k) a.values[k] = op(a.values[k], b.values[k]);
  return a;
}

// The window's quantities compared: volumes, energies [erg/cm], mean and largest loads. The
// pressure's work ∫ p_in Q dt leaves out the kinetic energy the flow carries in (series.csv's P_in
// counts it, the reference's P_in does not).
std::vector<std::pair<std::string, double>> window_quantities(const Waves& w) {
  const double span = w.Q.t.back() - w.Q.t.front();
  const indices::Ejection forward = indices::find_ejection(w.Q);
  return {{"Q_max", max_of(w.Q)},
          {"forward_volume", forward.empty() ? 0.0 : indices::ejection_integral(w.Q, forward)},
          {"net_volume", trapezoid(w.Q)},
          {"pressure_work", trapezoid(w.pressure_power)},
          {"dissipation", trapezoid(w.P_visc)},
          {"F_x_mean", trapezoid(w.F_x) / span},
          {"F_x_max", max_of(w.F_x)},
          {"M_mean", trapezoid(w.M) / span},
          {"M_max", max_of(w.M)}};
}

// Both solutions over [begin, end] (reference_series.csv and series.csv): their quantities, the
// gaps, and the embedded interval for the flow's dissipation, [∫ P_visc, ∫ (P_visc + D_pstab +
// D_supg)] (dissipation_cycle and dissipation_with_stabilisation_cycle of indices.json over the
// last cycle): does the body-fitted dissipation lie in it?
json compare_window(const contract::CsvTable& reference_series, const contract::CsvTable& series, double begin,
                    double end) {
  using S = contract::StepRecord;
  using R = contract::ReferenceRecord;
  const auto ref_wave = [&](auto member) { return series_wave(reference_series, member, begin, end); };
  const auto emb_wave = [&](auto member) { return series_wave(series, member, begin, end); };
  Waves ref, emb;
  ref.Q = ref_wave(&R::Q);
  ref.P_visc = ref_wave(&R::P_visc);
  ref.pressure_power = ref_wave(&R::P_in);  // p_in Q
  ref.F_x = ref_wave(&R::F_x);
  ref.M = ref_wave(&R::M);
  emb.Q = emb_wave(&S::Q_in);
  emb.P_visc = emb_wave(&S::P_visc);
  emb.pressure_power = combined(emb_wave(&S::p_in), emb.Q, std::multiplies<>());
  emb.F_x = emb_wave(&S::F_x);
  emb.M = emb_wave(&S::moment);
  emb.stabilisation = combined(emb_wave(&S::D_pstab), emb_wave(&S::D_supg), std::plus<>());
  if (ref.Q.t.size() < 2 || emb.Q.t.size() < 2)
    throw std::runtime_error("reference.body_fitted: fewer than two steps in [" + std::to_string(begin) + ", " +
                             std::to_string(end) + "] s");
  json reference = json::object(), embedded = json::object(), gap = json::object();
  const auto ref_values = window_quantities(ref), emb_values = window_quantities(emb);
  // A mean over a window can nearly cancel (the net volume, the mean drag and moment over a
  // cycle): no relative gap below 1e-3 of the quantity's own scale.
  const auto largest_magnitude = [](const indices::Waveform& w) {
    double m = 0;
    for (double v : w.values) m = std::max(m, std::abs(v));
    return m;
  };
  const double forward_volume = ref_values[1].second;
  const std::map<std::string, double> scale{{"net_volume", forward_volume},
                                            {"F_x_mean", largest_magnitude(ref.F_x)},
                                            {"M_mean", largest_magnitude(ref.M)}};
  for (std::size_t k = 0; k < ref_values.size(); ++k) {
    const auto& [name, value] = ref_values[k];
    reference[name] = value;
    embedded[name] = emb_values[k].second;
    const auto s = scale.find(name);
    const bool cancels = s != scale.end() && std::abs(value) < 1e-3 * s->second;
    gap[name] = cancels ? json(nullptr) : gap_of(emb_values[k].second, value);
  }
  const double lower = embedded["dissipation"], upper = lower + trapezoid(emb.stabilisation);
  const double truth = reference["dissipation"];
  // begin: the window's first step (series.csv has no row at t = 0)
  return json{{"begin", emb.Q.t.front()},
              {"end", end},
              {"body_fitted", reference},
              {"embedded", embedded},
              {"gap", gap},
              {"dissipation_interval",
               {{"lower", lower}, {"upper", upper}, {"body_fitted", truth}, {"contains", lower <= truth && truth <= upper}}}};
}

void write_transient(const fs::path& folder, const CaseConfig& config, const contract::CsvTable& series) {
  const double t_end = contract::column(series, &contract::StepRecord::t).back();
  const double begin = t_end - inlet_period(config);
  BodyFittedResult r;
  try {
    r = engine::bodyfitted::solve_body_fitted_fixed_leaflet(to_body_fitted_case(config, t_end));
  } catch (const engine::Divergence& e) {
    // Measured: at h = 1/16 under the paper's pulse it grows at the inlet (the traction inlet of
    // the unstabilised Galerkin form, docs/validation.md); 1/32 runs.
    throw std::runtime_error("reference.body_fitted: the body-fitted reference diverged (" + std::string(e.what()) +
                             "): refine reference.h (now " + std::to_string(config.reference.h) + " cm)");
  }

  contract::CsvWriter csv(folder / "reference_series.csv", contract::columns_of<contract::ReferenceRecord>());
  for (const BodyFittedLoads& l : r.history)
    csv.append(contract::row_of(contract::ReferenceRecord{l.t, l.Q, l.P_visc, l.P_in, l.F_x, l.F_y, l.M}));
  csv.commit();
  // Read back: the comparison integrates the file as written (the CSV's numbers read back exactly).
  const contract::CsvTable reference_series = contract::read_csv(folder / "reference_series.csv");

  json out = head(config, r, "transient");
  out["dt"] = config.time.dt;
  // Measured under the paper's pulse at p0 = 500 (docs/validation.md, "The fixed leaflet under the
  // pulse"): at 1/32 the reference's dissipation in the ramp down is 76 % off its finer levels',
  // at 1/16 it diverges at the inlet; 1/(32 sqrt 2) and 1/64 agree to 1.3e-4 over the forward
  // phase; over the whole cycle (once the flow reverses) 1/64 bursts, 1/(64 sqrt 2) and 1/128 agree
  // to 1e-3. A coarser reference is allowed (a weaker pulse may not need it) but flagged.
  constexpr double kConvergedForwardH = 0.0221, kConvergedCycleH = 0.01105;
  json warnings = json::array();
  if (config.reference.h > kConvergedForwardH)
    warnings.push_back("reference.h = " + std::to_string(config.reference.h) +
                       " cm is coarser than 0.0221 cm (1/(32 sqrt 2)), the coarsest size at which a transient "
                       "reference was measured converged (the paper's pulse, forward phase)");
  if (config.reference.h > kConvergedCycleH)
    warnings.push_back("reference.h = " + std::to_string(config.reference.h) +
                       " cm is coarser than 0.01105 cm (1/(64 sqrt 2)), the coarsest size at which a transient "
                       "reference was measured converged over the whole cycle (the paper's pulse at 45 degrees: "
                       "last_cycle is not a converged reference)");
  out["warnings"] = warnings;
  out["last_cycle"] = compare_window(reference_series, series, begin, t_end);
  // The pulse's driving phase [cycle start, + t2] (p_in = p0, then its ramp down): measured over
  // the first cycle from rest, the body-fitted ladder converges there and not once the flow
  // reverses (docs/validation.md, "The fixed leaflet under the pulse"); in a later cycle the phase
  // starts from the reversed flow's state, where no convergence was measured.
  if (config.inlet.kind == InletKind::paper_pulse)
    out["forward_phase"] = compare_window(reference_series, series, begin, begin + config.inlet.t2);
  write_json_atomically(folder / "reference.json", out);
}

}  // namespace

void write_reference(const fs::path& folder, const CaseConfig& config, const contract::CsvTable& series) {
  if (config.time.mode == TimeMode::steady)
    write_steady(folder, config, series);
  else
    write_transient(folder, config, series);
}

}  // namespace study
