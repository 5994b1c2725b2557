#include "study/case_indices.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "engine/common/errors.hpp"
#include "indices/ejection.hpp"
#include "indices/energy_loss.hpp"
#include "indices/orifice_area.hpp"
#include "indices/pressure_gradient.hpp"
#include "indices/severity.hpp"
#include "indices/units.hpp"
#include "contract/quantities.hpp"
#include "contract/records.hpp"
#include "study/config_rules.hpp"
#include "study/json_io.hpp"
#include "study/section_recorder.hpp"
#include "study/section_waves.hpp"
#include "study/series_wave.hpp"
#include "study/to_engine.hpp"

namespace study {

using contract::CsvTable;

namespace {

using indices::Waveform;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Waveform squared(const Waveform& w) {
  Waveform s = w;
  for (double& v : s.values) v *= v;
  return s;
}

// A call of the indices library that may reject its inputs (e.g. a non-positive gradient in
// Gorlin's square root): NaN and a warning instead of losing the whole case.
template <class F>
double guarded(const char* key, std::vector<std::string>& warnings, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    warnings.push_back(std::string(key) + ": " + e.what());
    return nan;
  }
}

// What an index reads: the sections V and A, and the vena contracta's and the Doppler's waveforms
// (a section's, an interpolation between two, or the envelope).
struct Choice {
  int ventricle, aorta;
  const SectionWaves *vena_contracta, *doppler;
  double vc_x;
};

// Every quantity of contract/quantities.hpp that depends on the sections, for one choice of them.
std::map<std::string, double> section_quantities(const CaseConfig& config, const SectionPlan& plan,
                                                 const std::vector<SectionWaves>& w, const Choice& c,
                                                 const indices::Ejection& ejection, const Waveform& valve_flow,
                                                 std::vector<std::string>& warnings) {
  const double rho = config.fluid.rho;
  const SectionWaves &v = w[c.ventricle], &a = w[c.aorta], &vc = *c.vena_contracta, &d = *c.doppler;
  const double area_v = section_width(config, plan.x[c.ventricle]);
  const double area_a = section_width(config, plan.x[c.aorta]);
  std::map<std::string, double> q;
  const auto mean_peak = [&](const Waveform& wave) { return indices::ejection_mean_and_peak(wave, ejection); };
  const auto catheter = mean_peak(indices::catheter_gradient(v.mean_pressure, vc.mean_pressure));
  const auto net = mean_peak(indices::net_gradient(v.mean_pressure, a.mean_pressure));
  const auto doppler = mean_peak(indices::doppler_gradient(rho, v.peak_velocity, d.peak_velocity));
  const auto simplified = mean_peak(indices::simplified_doppler_gradient_mmHg(d.peak_velocity));
  q["tpg_catheter_mean"] = catheter.mean;
  q["tpg_catheter_peak"] = catheter.peak;
  q["tpg_net_mean"] = net.mean;
  q["tpg_net_peak"] = net.peak;
  q["tpg_doppler_mean"] = doppler.mean;
  q["tpg_doppler_peak"] = doppler.peak;
  q["tpg_simplified_mean"] = indices::units::from_mmHg(simplified.mean);
  q["tpg_simplified_peak"] = indices::units::from_mmHg(simplified.peak);
  const double flow_mean = indices::ejection_mean(valve_flow, ejection);
  q["eoa_doppler"] = guarded("eoa_doppler", warnings, [&] {
    return indices::continuity_area(area_v, indices::velocity_time_integral(v.peak_velocity, ejection),
                                    indices::velocity_time_integral(d.peak_velocity, ejection));
  });
  q["eoa_gorlin_vc"] = guarded("eoa_gorlin_vc", warnings, [&] {
    return indices::gorlin_area_cm2(flow_mean, indices::units::to_mmHg(catheter.mean));
  });
  q["eoa_gorlin_net"] = guarded("eoa_gorlin_net", warnings, [&] {
    return indices::gorlin_area_cm2(flow_mean, indices::units::to_mmHg(net.mean));
  });
  q["eoa_true_jet"] = guarded("eoa_true_jet", warnings,
                              [&] { return indices::true_jet_area(vc.jet_area, valve_flow, ejection); });
  const double r = q["eoa_doppler"] / area_a;
  q["el_garcia"] = guarded("el_garcia", warnings, [&] {
    return indices::flow_weighted_energy_loss(indices::energy_loss_waveform(rho, d.peak_velocity, r), valve_flow,
                                              ejection);
  });
  q["el_garcia_true_jet"] = guarded("el_garcia_true_jet", warnings, [&] {
    return indices::flow_weighted_energy_loss(indices::energy_loss_waveform(rho, d.peak_velocity, vc.jet_area, area_a),
                                              valve_flow, ejection);
  });
  q["elco"] = guarded("elco", warnings, [&] { return indices::energy_loss_coefficient(q["eoa_doppler"], area_a); });
  q["pressure_recovery"] = indices::pressure_recovery(catheter.mean, net.mean);
  // The theory is linear in V_VC^2: its ejection mean uses the mean of V_VC^2.
  const double v_rms = std::sqrt(indices::ejection_mean(squared(d.peak_velocity), ejection));
  q["pressure_recovery_theory"] = guarded("pressure_recovery_theory", warnings,
                                          [&] { return indices::pressure_recovery_theory(rho, v_rms, r); });
  q["v_vc_peak"] = indices::ejection_peak(d.peak_velocity, ejection);
  q["v_v_peak"] = indices::ejection_peak(v.peak_velocity, ejection);
  q["dvi"] = q["v_v_peak"] / q["v_vc_peak"];
  q["vc_x"] = c.vc_x;
  // The true energy loss: mechanical energy flux V -> A over ejection per ejected volume.
  const double ejected = indices::ejection_integral(valve_flow, ejection);
  q["el_true"] = (indices::ejection_integral(v.energy_flux, ejection) -
                  indices::ejection_integral(a.energy_flux, ejection)) / ejected;
  return q;
}

}  // namespace

double section_width(const CaseConfig& config, double x) {
  const GeometryConfig& g = config.geometry;
  return 2.0 * detail::wall_height(g, x);
}

nlohmann::json severity_of(const nlohmann::json& quantities, double area_v) {
  using nlohmann::json;
  const auto value = [&](const char* key, const char* field = "value") { return number_of(quantities.at(key).at(field)); };
  const double v_jet = indices::units::to_m_per_s(value("v_vc_peak"));
  const auto gradient_class = indices::classify_gradient(indices::units::to_mmHg(value("tpg_doppler_mean")), v_jet);
  json severity{{"tpg", {{"class", indices::to_string(gradient_class.grade)}, {"reason", gradient_class.reason}}}};
  const double eoa_cm2 = value("eoa_doppler", "clinical");
  if (std::isfinite(eoa_cm2) && eoa_cm2 > 0) {
    const auto area_class = indices::classify_area(eoa_cm2, v_jet);
    severity["eoa"] = {{"class", indices::to_string(area_class.grade)}, {"reason", area_class.reason}};
  } else {
    severity["eoa"] = {{"class", "n/a"}, {"reason", "no Doppler EOA"}};
  }
  // The scale-free classes: the velocity ratio and the true effective area over the upstream area.
  const auto ratio_class = [&](double ratio, const char* what) -> json {
    if (!(std::isfinite(ratio) && ratio > 0)) return {{"class", "n/a"}, {"reason", std::string("no ") + what}};
    return {{"class", indices::to_string(indices::classify_velocity_ratio(ratio).grade)}, {"reason", ""}};
  };
  severity["dvi"] = ratio_class(value("dvi"), "velocity ratio");
  severity["eoa_ratio"] = ratio_class(value("eoa_true_jet") / area_v, "true jet area");
  return severity;
}

nlohmann::json compute_indices(const CaseConfig& config, const SectionPlan& plan, const CsvTable& sections,
                               const CsvTable& series, double t_end) {
  using nlohmann::json;
  const bool steady = config.time.mode == TimeMode::steady;
  const double period = steady ? 1.0 : inlet_period(config);
  const double cycle_begin = t_end - period;
  std::vector<std::string> warnings;

  const std::vector<SectionWaves> w = split_sections(plan, sections, cycle_begin, t_end);
  const Waveform& valve_flow = w[plan.valve].flow_rate;
  const indices::Ejection ejection = indices::find_ejection(valve_flow);
  if (ejection.empty()) throw std::runtime_error("no forward flow through the valve section in the last cycle: no ejection, no index");
  // The step of peak valve flow fixes the vena contracta (then held like a Doppler beam).
  const auto peak = std::max_element(valve_flow.values.begin(), valve_flow.values.end()) - valve_flow.values.begin();
  std::vector<double> jet_at_peak(plan.x.size());
  for (std::size_t s = 0; s < plan.x.size(); ++s) jet_at_peak[s] = w[s].jet_area.values[peak];
  const double vc_x = vena_contracta_x(plan, jet_at_peak, config.sections);
  if (std::isnan(vc_x)) throw std::runtime_error("no forward jet downstream of the leaflet at peak flow: no vena contracta");

  // The vena-contracta waveforms: at vc_x, or the envelope over the candidates.
  const bool envelope = config.sections.vena_contracta == VenaContractaKind::envelope;
  const SectionWaves vc_waves = envelope ? envelope_of(plan, w, config.sections.aorta_x) : waves_at(plan, w, vc_x);
  const SectionWaves* fixed_doppler = plan.doppler >= 0 ? &w[plan.doppler] : nullptr;
  const Choice base{plan.ventricle, plan.aorta, &vc_waves, fixed_doppler ? fixed_doppler : &vc_waves, vc_x};
  const auto values = section_quantities(config, plan, w, base, ejection, valve_flow, warnings);
  std::vector<std::string> ignored;
  const auto shifted = [&](double sign) {
    // The envelope has no section to shift: only V and A move. The argmin's shift goes to the
    // nearest candidate (the paper's rule), a centroid's is interpolated like the centroid.
    const double x = vc_x + sign * plan.shift;
    const SectionWaves vc_shifted = envelope                                      ? vc_waves
                                    : config.sections.vena_contracta_tolerance > 0 ? waves_at(plan, w, x)
                                                                                   : w[nearest_candidate(plan, x)];
    const Choice c{sign < 0 ? plan.ventricle_minus : plan.ventricle_plus, sign < 0 ? plan.aorta_minus : plan.aorta_plus,
                   &vc_shifted, fixed_doppler ? fixed_doppler : &vc_shifted, vc_x};
    return section_quantities(config, plan, w, c, ejection, valve_flow, ignored);
  };
  const auto minus = shifted(-1.0), plus = shifted(+1.0);

  // Whole-domain truth and the cycle's energy balance from the series.
  using S = contract::StepRecord;
  const auto cycle = [&](auto member) { return series_wave(series, member, cycle_begin, t_end); };
  const auto integral = [&](auto member) { return trapezoid(cycle(member)); };
  const auto change = [&](auto member) {
    const Waveform c = cycle(member);
    return c.values.back() - c.values.front();
  };
  std::map<std::string, double> all = values;
  const auto over_cycle = [&](auto member) { return steady ? contract::column(series, member).front() : integral(member); };
  all["dissipation_cycle"] = over_cycle(&S::P_visc);
  // The viscous part plus what the spatial stabilisations dissipate (pressure, SUPG): both terms
  // vanish with h, so both quantities tend to the flow's dissipation (not D_time, which vanishes
  // with dt, nor the outlet's backflow term, a boundary model). On the default study's meshes
  // dissipation_cycle grows and this mostly falls as h is halved, their gap shrinking about as h
  // (measured: docs/validation.md, "The flow alone under a frozen motion").
  all["dissipation_with_stabilisation_cycle"] =
      all["dissipation_cycle"] + over_cycle(&S::D_pstab) + over_cycle(&S::D_supg);
  const Waveform q_cycle = cycle(&S::Q_valve);
  double forward = 0, total = 0;
  {
    Waveform q_full = q_cycle;
    for (double& v : q_full.values) v *= 2.0;  // the series holds the half channel
    const indices::Ejection forward_flow = indices::find_ejection(q_full);
    forward = forward_flow.empty() ? 0.0 : indices::ejection_integral(q_full, forward_flow);
    total = trapezoid(q_full);
  }
  all["forward_volume"] = forward;
  all["backward_volume"] = forward - total;
  all["regurgitant_fraction"] = forward > 0 ? (forward - total) / forward : nan;
  all["ejection_flow_mean"] = indices::ejection_mean(valve_flow, ejection);

  json quantities = json::object();
  for (const contract::QuantityInfo& info : contract::kQuantities) {
    const std::string key(info.key);
    const double v = all.count(key) ? all.at(key) : nan;
    double clinical = nan;
    if (info.clinical == "mmHg") clinical = indices::units::to_mmHg(v);
    else if (info.clinical == "m/s") clinical = indices::units::to_m_per_s(v);
    else if (info.clinical == "cm^2" && std::isfinite(v))
      clinical = v / section_width(config, plan.x[plan.aorta]) * indices::units::nominal_aortic_area_cm2();
    json entry{{"value", number_or_null(v)}, {"unit", std::string(info.unit)}, {"clinical", number_or_null(clinical)},
               {"clinical_unit", std::string(info.clinical)}, {"minus", nullptr}, {"plus", nullptr}};
    if (values.count(key) && key != "vc_x") {
      entry["minus"] = number_or_null(minus.at(key));
      entry["plus"] = number_or_null(plus.at(key));
    }
    quantities[key] = entry;
  }

  const double area_v = section_width(config, plan.x[plan.ventricle]);
  const double dynamic = 0.5 * config.fluid.rho *
                         indices::ejection_mean(squared(base.doppler->peak_velocity), ejection);
  json dimensionless{{"eoa_doppler_over_av", number_or_null(all["eoa_doppler"] / area_v)},
                     {"eoa_gorlin_vc_over_av", number_or_null(all["eoa_gorlin_vc"] / area_v)},
                     {"eoa_gorlin_net_over_av", number_or_null(all["eoa_gorlin_net"] / area_v)},
                     {"eoa_true_jet_over_av", number_or_null(all["eoa_true_jet"] / area_v)},
                     {"tpg_catheter_over_dynamic", number_or_null(all["tpg_catheter_mean"] / dynamic)},
                     {"tpg_net_over_dynamic", number_or_null(all["tpg_net_mean"] / dynamic)},
                     {"el_garcia_over_tpg_net", number_or_null(all["el_garcia"] / all["tpg_net_mean"])},
                     {"el_true_over_tpg_net", number_or_null(all["el_true"] / all["tpg_net_mean"])},
                     {"simplified_over_doppler", number_or_null(all["tpg_simplified_mean"] / all["tpg_doppler_mean"])}};

  const json severity = severity_of(quantities, area_v);

  // Energy over the last cycle [erg/cm] (every term of SPEC §3).
  json energy{{"inlet", integral(&S::P_in)},          {"outlet", integral(&S::P_out)},
              {"viscous", integral(&S::P_visc)},      {"valve", integral(&S::P_valve)},
              {"time", integral(&S::D_time)},         {"pstab", integral(&S::D_pstab)},
              {"supg", integral(&S::D_supg)},         {"backflow", integral(&S::D_backflow)},
              {"structure", integral(&S::D_struct)},  {"clamp", integral(&S::P_clamp)},
              {"kinetic_change", change(&S::E_k)},    {"structure_change", change(&S::E_s)},
              {"history", integral(&S::dEh_dt)},      {"structure_history", integral(&S::dEsh_dt)},
              {"residual", integral(&S::P_num)}};
  // (A steady case's series holds the state twice, at t = 0 and 1: the integrals are its rates.)

  // Quality flags.
  json quality;
  {
    const Waveform p_in = cycle(&S::p_in), q_in = cycle(&S::Q_in), pstab = cycle(&S::D_pstab), p_num = cycle(&S::P_num),
                   visc = cycle(&S::P_visc), iterations = cycle(&S::coupling_iterations), condition = cycle(&S::multiplier_condition);
    double inlet_power_max = 0;
    for (std::size_t k = 0; k < p_in.t.size(); ++k) inlet_power_max = std::max(inlet_power_max, p_in.values[k] * q_in.values[k]);
    double leakage = 0, residual = 0, iterations_sum = 0;
    const double visc_max = max_of(visc);
    for (std::size_t k = 0; k < p_in.t.size(); ++k) {
      const double power = p_in.values[k] * q_in.values[k];
      if (power >= 0.1 * inlet_power_max && power > 0) leakage = std::max(leakage, pstab.values[k] / power);
      residual = std::max(residual, std::abs(p_num.values[k]) / visc_max);
      iterations_sum += iterations.values[k];
    }
    quality["leakage_max"] = number_or_null(leakage);
    quality["energy_residual_max"] = number_or_null(residual);
    quality["coupling_iterations_max"] = max_of(iterations);
    quality["coupling_iterations_mean"] = iterations_sum / static_cast<double>(iterations.t.size());
    quality["multiplier_condition_max"] = number_or_null(max_of(condition));
    // Periodicity: the last cycle against the one before (dissipation and forward volume).
    if (!steady && cycle_begin - period > -1e-9) {
      const Waveform previous = series_wave(series, &S::P_visc, cycle_begin - period, cycle_begin);
      const double last = integral(&S::P_visc), before = trapezoid(previous);
      const double one_apart = std::abs(last - before) / std::abs(last);
      quality["periodicity"] = number_or_null(one_apart);
      // A response with a period of two cycles alternates: the cycle two before agrees better.
      quality["periodicity_two_apart"] = nullptr;
      if (cycle_begin - 2 * period > -1e-9) {
        const double two_before = trapezoid(series_wave(series, &S::P_visc, cycle_begin - 2 * period, cycle_begin - period));
        const double two_apart = std::abs(last - two_before) / std::abs(last);
        quality["periodicity_two_apart"] = number_or_null(two_apart);
        if (config.time.periodicity <= 0 && one_apart > 0.01 && two_apart < one_apart / 3)
          warnings.push_back("the cycles alternate: the last cycle's dissipation differs by " + engine::to_text(100 * one_apart) +
                             " % from the one before but by " + engine::to_text(100 * two_apart) +
                             " % from the one two before; the response may have a period of two cycles, which one "
                             "cycle's indices do not represent (time.periodicity > 0 detects it and averages the two)");
      }
    } else {
      quality["periodicity"] = nullptr;
      if (!steady) warnings.push_back("one cycle only: periodicity not checked (the first cycle starts from rest)");
    }
    // The aorta section must sit on the pressure plateau after the recovery.
    const auto mean_p = [&](int s) { return indices::ejection_mean(w[s].mean_pressure, ejection); };
    // From the vena contracta's section, also with the envelope (whose lowest pressure travels
    // with the jet's head, up to A).
    const double recovery =
        mean_p(plan.aorta) - indices::ejection_mean(waves_at(plan, w, vc_x).mean_pressure, ejection);
    const double further = mean_p(plan.aorta_plus) - mean_p(plan.aorta);
    bool ok = true;
    std::string message = "the pressure has recovered at A";
    if (plan.aorta_plus == plan.aorta || plan.x[plan.aorta] + plan.shift >= config.geometry.length) {
      ok = false;
      message = "A lies within a quarter leaflet length of the outlet (the outlet condition sets the pressure there)";
    } else if (std::abs(further) > 0.05 * std::abs(recovery)) {
      ok = false;
      message = "the section-mean pressure still changes by " + engine::to_text(further) + " dyn/cm^2 over the next " +
                engine::to_text(plan.shift) + " cm after A (" + engine::to_text(100.0 * further / recovery) +
                " % of the recovery VC -> A): A sits before the plateau";
    }
    if (!ok) warnings.push_back("aorta plateau: " + message);
    quality["aorta_plateau"] = {{"ok", ok}, {"message", message}};
    quality["warnings"] = warnings;
  }

  // The Doppler: the protocol's section, the vena contracta, or (the envelope) where the peak
  // velocity is highest at peak flow.
  double doppler_x = plan.doppler >= 0 ? plan.x[plan.doppler] : vc_x;
  if (envelope && plan.doppler < 0) {
    const std::vector<int> up_to_aorta = candidates_up_to(plan, config.sections.aorta_x);
    const int fastest = *std::max_element(up_to_aorta.begin(), up_to_aorta.end(), [&](int a, int b) {
      return w[a].peak_velocity.values[peak] < w[b].peak_velocity.values[peak];
    });
    doppler_x = plan.x[fastest];
  }
  const auto& q_t = valve_flow.t;
  json result{{"schema_version", 1},
              {"last_cycle", {{"begin", cycle_begin}, {"end", t_end}}},
              {"cycles", steady ? 0L : std::lround(t_end / period)},
              {"ejection", {{"begin", ejection.intervals.front().start}, {"end", ejection.intervals.back().end}}},
              {"peak_flow_time", q_t[peak]},
              {"sections",
               {{"ventricle_x", plan.x[plan.ventricle]},
                {"aorta_x", plan.x[plan.aorta]},
                {"vena_contracta_x", vc_x},
                {"doppler_x", doppler_x},
                {"valve_x", plan.x[plan.valve]}}},
              {"areas",
               {{"ventricle", area_v},
                {"aorta", section_width(config, plan.x[plan.aorta])},
                {"nominal_aortic_diameter_cm", indices::units::nominal_aortic_diameter_cm}}},
              {"quantities", quantities},
              {"dimensionless", dimensionless},
              {"severity", severity},
              {"energy_cycle", energy},
              {"quality", quality}};
  return result;
}

const std::vector<std::string>& periodicity_quantities() {
  static const std::vector<std::string> keys{"el_true",       "dissipation_cycle", "tpg_catheter_mean", "tpg_net_mean",
                                             "tpg_doppler_mean", "eoa_doppler",    "eoa_gorlin_net",    "eoa_true_jet",
                                             "el_garcia",     "elco",              "forward_volume"};
  return keys;
}

double cycle_change(const nlohmann::json& previous, const nlohmann::json& last) {
  double change = nan;
  for (const std::string& key : periodicity_quantities()) {
    const auto value = [&](const nlohmann::json& j) {
      const auto& v = j.at("quantities").at(key).at("value");
      return v.is_number() ? v.get<double>() : nan;
    };
    const double a = value(previous), b = value(last);
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    const double scale = std::max(std::abs(a), std::abs(b));
    const double d = scale > 0 ? std::abs(a - b) / scale : 0.0;
    change = std::isnan(change) ? d : std::max(change, d);
  }
  return change;
}

}  // namespace study
