#include "reports/figures.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <tuple>
#include <utility>

#include "indices/agreement.hpp"
#include "reports/error.hpp"
#include "reports/plot.hpp"
#include "reports/snapshot.hpp"
#include "contract/atomic_file.hpp"
#include "contract/quantities.hpp"
#include "contract/records.hpp"

namespace reports {

namespace fs = std::filesystem;

namespace {

std::string unit_text(std::string u) {  // plain-text units for images
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"^2", "²"}, {"^3", "³"}}) {
    std::size_t p = 0;
    while ((p = u.find(from, p)) != std::string::npos) u.replace(p, from.size(), to), p += to.size();
  }
  return u;
}

std::string fmt(double v, int digits = 3) { return format_number(v, digits); }

using contract::AxisRecord;
using contract::ProfileRecord;
using contract::SectionRecord;
using contract::StepRecord;

// A column of the case's series.csv, by StepRecord member; null when the file lacks it.
template <class T>
const std::vector<double>* column_or_null(const CaseData& c, T StepRecord::*member) {
  const std::string_view name = contract::column_of(member);
  if (!c.series || !c.series->has(name)) return nullptr;
  return &c.series->column(name);
}

// Rows of a long-format table whose column of `member` equals `value` (within tol).
template <class Record, class T>
std::vector<std::size_t> rows_where(const CsvTable& t, T Record::*member, double value, double tol) {
  std::vector<std::size_t> out;
  const auto& col = contract::column(t, member);
  for (std::size_t i = 0; i < col.size(); ++i)
    if (std::abs(col[i] - value) <= tol) out.push_back(i);
  return out;
}

std::vector<double> pick(const std::vector<double>& col, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  for (auto r : rows) out.push_back(col[r]);
  return out;
}

double section(const CaseData& c, const std::string& key) {
  if (!c.indices.contains("sections")) return std::nan("");
  return json_number(c.indices["sections"], key, c.indices_file);
}

}  // namespace

Image ImageSink::save(const cv::Mat& image, const std::string& name, std::string alt, std::string caption) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 3}))
    throw ReportError("cannot encode " + name + ".png");
  contract::write_file_atomically(dir_ / "img" / (name + ".png"),
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  ++count_;
  written_.push_back(name + ".png");
  return {"img/" + name + ".png", std::move(alt), std::move(caption)};
}

CaseStyles::CaseStyles(const StudyData& study) {
  for (std::size_t i = 0; i < study.cases.size(); ++i) slot[study.cases[i].name] = i;
}
std::size_t CaseStyles::index(const CaseData& c) const {
  auto it = slot.find(c.name);
  return it == slot.end() ? 0 : it->second;
}
cv::Scalar CaseStyles::color(const CaseData& c) const { return palette(index(c)); }
std::string CaseStyles::label(const CaseData& c) {
  return c.name + " (grade " + format_number(c.grade, 3) + ")";
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) {
      x.push_back(a[i]);
      y.push_back(b[i]);
    }
  return indices::spearman(x, y).value_or(std::nan(""));
}

double figure6_time(const CaseData& c) {
  if (!c.axis || c.axis->rows() == 0) return std::nan("");
  const auto& t = contract::column(*c.axis, &AxisRecord::t);
  for (double v : t)
    if (std::abs(v - 2.67) <= 1e-6) return v;
  return t.front();
}

std::vector<Image> figure5(const StudyData& study, const CaseStyles& styles, ImageSink& sink) {
  struct Panel {
    double StepRecord::*column;
    std::string name, title, ylabel, caption;
  };
  const std::vector<Panel> panels{
      {&StepRecord::p_in, "fig5_p_in", "Inlet pressure p_in(t)", "p_in [dyn/cm²]",
       "Paper Fig. 5 (top left): imposed inlet pressure (series.csv p_in)."},
      {&StepRecord::tip_y, "fig5_tip_y", "Leaflet tip ordinate", "tip y [cm]",
       "Paper Fig. 5 (top right): tip ordinate 1 − L sin θ (series.csv tip_y); the plateaus are the opening stops."},
      {&StepRecord::P_valve, "fig5_p_valve", "Structure power P_valve", "P_valve [erg/(s·cm)]",
       "Paper Fig. 5 (bottom left): power given by the fluid to the leaflet (series.csv P_valve)."},
      {&StepRecord::P_visc, "fig5_p_visc", "Viscous dissipation P_visc", "P_visc [erg/(s·cm)]",
       "Paper Fig. 5 (bottom right): viscous dissipation over the whole domain (series.csv P_visc)."}};
  std::vector<Image> out;
  for (const auto& p : panels) {
    PlotSpec spec;
    spec.size = {900, 620};  // shown two per row
    spec.title = p.title;
    spec.xlabel = "t [s]";
    spec.ylabel = p.ylabel;
    spec.y_zero = p.column != &StepRecord::tip_y;
    for (const auto& c : study.cases) {
      if (!c.complete()) continue;
      const auto* y = column_or_null(c, p.column);
      const auto* t = column_or_null(c, &StepRecord::t);
      if (!y || !t)
        throw ReportError((c.dir / "series.csv").string() + ": no column '" + std::string(contract::column_of(p.column)) +
                          "' or 't'");
      const std::size_t i = styles.index(c);
      spec.series.push_back({CaseStyles::label(c), *t, *y, palette(i), line_style(i), Marker::none, 3, {}});
    }
    out.push_back(sink.save(line_plot(spec).image, p.name, p.title, p.caption));
  }
  return out;
}

Image figure6(const std::vector<const CaseData*>& cases, const CaseStyles& styles, ImageSink& sink,
              const std::string& name) {
  PlotSpec spec;
  spec.xlabel = "x [cm]";
  spec.ylabel = "pressure [dyn/cm²]";
  std::set<double> times;
  for (const CaseData* c : cases) {
    if (!c->axis || c->axis->rows() == 0) continue;
    const double t = figure6_time(*c);
    times.insert(t);
    const auto rows = rows_where(*c->axis, &AxisRecord::t, t, 1e-12 * std::max(1.0, std::abs(t)));
    const auto x = pick(contract::column(*c->axis, &AxisRecord::x), rows);
    const cv::Scalar color = styles.color(*c);
    const std::string who = cases.size() > 1 ? c->name + ": " : "";
    spec.series.push_back({who + "static p", x, pick(contract::column(*c->axis, &AxisRecord::p), rows), color, LineStyle::solid, Marker::none, 3, {}});
    spec.series.push_back({who + "total p + ρ/2|u|²", x, pick(contract::column(*c->axis, &AxisRecord::p_total), rows), color, LineStyle::dashed,
                           Marker::none, 3, {}});
    const double vc = section(*c, "vena_contracta_x");
    if (std::isfinite(vc)) spec.vlines.push_back({vc, who + "vena contracta", color, LineStyle::dotted});
  }
  std::string when;
  for (double t : times) when += (when.empty() ? "" : ", ") + fmt(t, 4);
  spec.title = "Pressure along the axis y = 0, t = " + when + " s";
  if (cases.size() > 1) {  // colour = case, line style = quantity
    for (const CaseData* c : cases) spec.legend.push_back({CaseStyles::label(*c), styles.color(*c), LineStyle::solid});
    spec.legend.push_back({"static p", {30, 30, 30}, LineStyle::solid});
    spec.legend.push_back({"total p + ρ/2|u|²", {30, 30, 30}, LineStyle::dashed});
    spec.legend.push_back({"vena contracta", {30, 30, 30}, LineStyle::dotted});
    spec.legend_right = true;
  }
  spec.y_zero = true;
  const std::string caption =
      "Paper Fig. 6: static pressure p and total pressure p + ρ/2|u|² along the axis (axis.csv) at the snapshot "
      "t = " + when + " s (t = 2.67 s when the protocol has that snapshot, else its first); dotted: the vena "
      "contracta x (indices.json sections.vena_contracta_x). The static pressure drops through the valve and "
      "partly recovers; the total pressure does not recover.";
  return sink.save(line_plot(spec).image, name, spec.title, caption);
}

namespace {

// The factors that colour and mark the cases of a sweep (summary.json agreement.factors): the flow
// and the aorta size when swept, else the first factors that are not the grade parameter. Empty
// for a study of single cases (each case then has its own style).
std::pair<std::string, std::string> sweep_styles(const StudyData& study) {
  std::vector<std::string> factors;
  if (study.summary.contains("agreement") && study.summary["agreement"].is_object() &&
      study.summary["agreement"].contains("factors") && study.summary["agreement"]["factors"].is_array())
    for (const Json& f : study.summary["agreement"]["factors"])
      if (f.is_object() && f.contains("path") && f["path"].is_string()) factors.push_back(f["path"].get<std::string>());
  std::string grade;
  if (study.protocol && study.protocol->contains("sweep") && (*study.protocol)["sweep"].is_object())
    grade = (*study.protocol)["sweep"].value("grade", "");
  factors.erase(std::remove(factors.begin(), factors.end(), grade), factors.end());
  if (factors.empty() || grade.empty()) return {};
  auto take = [&](const std::string& preferred) {
    auto it = std::find(factors.begin(), factors.end(), preferred);
    if (it == factors.end()) it = factors.begin();
    if (it == factors.end()) return std::string();
    std::string k = *it;
    factors.erase(it);
    return k;
  };
  std::string colour = take("inlet.stroke_volume");
  std::string marker = take("geometry.aorta_height");
  return {colour, marker};
}

const Json* agreement_of(const StudyData& study, const std::string& key) {
  if (!study.summary.contains("agreement") || !study.summary["agreement"].is_object() ||
      !study.summary["agreement"].contains("indices") || !study.summary["agreement"]["indices"].is_array())
    return nullptr;
  for (const Json& e : study.summary["agreement"]["indices"])
    if (e.is_object() && e.value("quantity", "") == key && e.contains("overall")) return &e["overall"];
  return nullptr;
}

std::string short_key(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string value_text(const Json& v) { return v.is_number() ? fmt(v.get<double>(), 3) : v.dump(); }

// The colour and marker of each case of a sweep (by its values of the two style factors) and the
// legend that names them; empty keys for a study of single cases.
struct SweepMarkers {
  std::string colour_key, marker_key;
  std::vector<std::size_t> colour_of, marker_of;
  std::vector<LegendItem> legend;
};

SweepMarkers sweep_markers(const StudyData& study, const std::vector<const CaseData*>& cases) {
  SweepMarkers m;
  std::tie(m.colour_key, m.marker_key) = sweep_styles(study);
  m.colour_of.assign(cases.size(), 0);
  m.marker_of.assign(cases.size(), 0);
  if (m.colour_key.empty()) return m;
  std::vector<Json> colour_values, marker_values;
  auto slot = [](std::vector<Json>& values, const Json& v) {
    auto it = std::find(values.begin(), values.end(), v);
    if (it == values.end()) it = values.insert(values.end(), v);
    return static_cast<std::size_t>(it - values.begin());
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    m.colour_of[i] = slot(colour_values, cases[i]->config_value(m.colour_key));
    if (!m.marker_key.empty()) m.marker_of[i] = slot(marker_values, cases[i]->config_value(m.marker_key));
  }
  for (std::size_t k = 0; k < colour_values.size(); ++k)
    m.legend.push_back({short_key(m.colour_key) + " = " + value_text(colour_values[k]), palette(k), LineStyle::none,
                        Marker::circle});
  for (std::size_t k = 0; k < marker_values.size(); ++k)
    m.legend.push_back({short_key(m.marker_key) + " = " + value_text(marker_values[k]), {90, 90, 90}, LineStyle::none,
                        marker_kind(k)});
  return m;
}

}  // namespace

std::vector<Image> index_vs_truth(const StudyData& study, const CaseStyles& styles, ImageSink& sink) {
  std::vector<Image> out;
  const auto cases = study.complete_by_grade();
  if (cases.empty()) return out;
  std::vector<double> truth, truth_error;
  for (const CaseData* c : cases) {
    truth.push_back(c->value("el_true"));
    truth_error.push_back(c->uncertainty("el_true"));
  }
  const Json* rankings = study.summary.contains("rankings") && study.summary["rankings"].is_array()
                             ? &study.summary["rankings"] : nullptr;
  const SweepMarkers markers = sweep_markers(study, cases);
  const std::string& colour_key = markers.colour_key;
  const std::string& marker_key = markers.marker_key;
  for (const auto& q : contract::kQuantities) {
    const std::string key(q.key);
    if (key == "el_true") continue;
    std::vector<double> y, y_error;
    bool any = false, bars = false;
    for (const CaseData* c : cases) {
      y.push_back(c->value(key));
      y_error.push_back(c->uncertainty(key));
      any = any || std::isfinite(y.back());
      bars = bars || std::isfinite(y_error.back()) || std::isfinite(truth_error[y.size() - 1]);
    }
    if (!any) continue;
    PlotSpec spec;
    spec.size = {820, 640};
    spec.title = key;
    spec.xlabel = "true energy loss el_true [" + unit_text(cases.front()->unit("el_true")) + "]";
    spec.ylabel = std::string(key) + " [" + unit_text(cases.front()->unit(key)) + "]";
    if (colour_key.empty()) {
      Series line{"", truth, y, {150, 150, 150}, LineStyle::dotted, Marker::none, 2, {}, {}, {}};
      spec.series.push_back(line);  // grade order
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::size_t s = styles.index(*cases[i]);
        spec.series.push_back({CaseStyles::label(*cases[i]), {truth[i]}, {y[i]}, palette(s), LineStyle::none,
                               marker_kind(s), 3, {}, {truth_error[i]}, {y_error[i]}});
      }
    } else {
      for (std::size_t i = 0; i < cases.size(); ++i)
        spec.series.push_back({"", {truth[i]}, {y[i]}, palette(markers.colour_of[i]), LineStyle::none,
                               marker_kind(markers.marker_of[i]), 3, {}, {truth_error[i]}, {y_error[i]}});
      spec.legend = markers.legend;
      spec.legend_right = true;
      spec.size = {1000, 640};
    }
    if (const Json* a = agreement_of(study, key); a && !colour_key.empty()) {
      const double rho = json_number(*a, "spearman", study.summary_file), tau = json_number(*a, "kendall", study.summary_file);
      spec.subtitle.push_back("Spearman ρ_s = " + (std::isfinite(rho) ? fmt(rho, 3) : std::string("n/a")) +
                              ", Kendall τ_b = " + (std::isfinite(tau) ? fmt(tau, 3) : std::string("n/a")) +
                              " with el_true over " + std::to_string(a->value("n", 0)) + " cases");
      spec.subtitle.push_back("discordant pairs: " + std::to_string(a->value("discordant", 0)) + " of " +
                              std::to_string(a->value("pairs", 0)) +
                              (bars ? " (" + std::to_string(a->value("discordant_beyond_uncertainty", 0)) +
                                          " beyond the error bars)"
                                    : std::string(" (no error bars: uncertainty.mesh_ratio = 1)")));
    } else {
      const Json* ranked = nullptr;
      if (rankings)
        for (const Json& r : *rankings)
          if (r.is_object() && r.value("quantity", "") == key && r.value("slice", "").empty()) ranked = &r;
      if (ranked) {
        const double rho = json_number(*ranked, "spearman_el_true", study.summary_file);
        const bool mono = ranked->value("monotone", false);
        spec.subtitle.push_back("Spearman ρ_s with el_true = " + (std::isfinite(rho) ? fmt(rho, 3) : std::string("n/a")) +
                                " (summary.json)");
        spec.subtitle.push_back("expected " + ranked->value("expected", std::string("?")) + " with grade: " +
                                (mono ? "monotone" : "NOT monotone"));
      } else {
        const double rho = spearman(truth, y);
        spec.subtitle.push_back("Spearman ρ_s with el_true = " + (std::isfinite(rho) ? fmt(rho, 3) : std::string("n/a")) +
                                " (computed here; not ranked)");
      }
    }
    const std::string style_text =
        colour_key.empty() ? "one marker per complete case; the dotted line joins the cases in grade order"
                           : "one marker per complete case, coloured by " + colour_key +
                                 (marker_key.empty() ? std::string() : ", shaped by " + marker_key);
    out.push_back(sink.save(line_plot(spec).image, "truth_" + key, key + " against el_true",
                            key + " (" + std::string(q.label) + ") against the true energy loss, " + style_text +
                                (bars ? "; bars: the grid-convergence error bars from the companion runs" : "") + "."));
  }
  return out;
}

std::optional<Image> recovery_against_area(const StudyData& study, const CaseStyles& styles, ImageSink& sink) {
  // Garcia's theory PR = ρ V² r (1 − r), r = EOA / A_A: with the ejection-rms jet velocity the
  // case's own theory value gives ρ V² = PR_theory / (r (1 − r)), so every case falls on the one
  // curve r (1 − r) if the theory holds. Cases with r ≥ 1 (no theory) are left out and counted.
  const auto cases = study.complete_by_grade();
  const SweepMarkers markers = sweep_markers(study, cases);
  PlotSpec spec;
  spec.title = "Pressure recovery against EOA / aortic area";
  spec.xlabel = "r = EOA_Doppler / A_A [1]";
  spec.ylabel = "pressure recovery / (ρ V_VC²) [1]";
  int shown = 0, left_out = 0;
  bool bars = false;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseData& c = *cases[i];
    const double area = c.indices.contains("areas") ? json_number(c.indices["areas"], "aorta", c.indices_file) : NAN;
    const double r = c.value("eoa_doppler") / area, theory = c.value("pressure_recovery_theory");
    const double scale = r * (1.0 - r) / theory;  // 1 / (ρ V²)
    if (!(std::isfinite(scale) && scale > 0.0 && std::isfinite(c.value("pressure_recovery")))) {
      ++left_out;
      continue;
    }
    const double x_error = c.uncertainty("eoa_doppler") / area, y_error = c.uncertainty("pressure_recovery") * scale;
    bars = bars || std::isfinite(x_error) || std::isfinite(y_error);
    const std::size_t colour = markers.colour_key.empty() ? styles.index(c) : markers.colour_of[i];
    const Marker marker = marker_kind(markers.colour_key.empty() ? styles.index(c) : markers.marker_of[i]);
    spec.series.push_back({markers.colour_key.empty() ? CaseStyles::label(c) : "", {r}, {c.value("pressure_recovery") * scale},
                           palette(colour), LineStyle::none, marker, 3, {}, {x_error}, {y_error}});
    ++shown;
  }
  if (shown == 0) return std::nullopt;
  Series curve{"Garcia 2003: r (1 − r)", {}, {}, {40, 40, 40}, LineStyle::solid, Marker::none, 2, {}, {}, {}};
  for (int k = 0; k <= 100; ++k) {
    curve.x.push_back(k / 100.0);
    curve.y.push_back(k / 100.0 * (1.0 - k / 100.0));
  }
  spec.series.push_back(curve);
  spec.y_zero = true;
  if (!markers.colour_key.empty()) {
    spec.legend = markers.legend;
    spec.legend.push_back({curve.label, curve.color, LineStyle::solid, Marker::none});
    spec.legend_right = true;
    spec.size = {1000, 640};
  } else {
    spec.size = {820, 640};
  }
  spec.subtitle.push_back(std::to_string(shown) + " cases" +
                          (left_out ? ", " + std::to_string(left_out) + " left out (EOA ≥ A_A: no theory)" : std::string()));
  return sink.save(line_plot(spec).image, "recovery_vs_area", "pressure recovery against EOA / aortic area",
                   "The recovered pressure between the vena contracta and the aorta (pressure_recovery = TPG_VC − "
                   "TPG_net, the amount by which the Doppler gradient overstates the catheter's net one), divided by "
                   "ρ V_VC² (ejection rms), against r = EOA_Doppler / A_A, with Garcia's theory r (1 − r) (2003; "
                   "Baumgartner 1999: largest where the aorta is small relative to the jet)" +
                       std::string(bars ? "; bars: the grid-convergence error bars from the companion runs" : "") + ".");
}

std::vector<Image> comparison_bars(const StudyData& study, ImageSink& sink) {
  std::vector<Image> out;
  const auto cases = study.complete_by_grade();
  if (cases.empty() || cases.size() > kMaxBarCases) return out;
  auto chart = [&](const std::string& name, const std::string& title, const std::string& ylabel,
                   const std::vector<std::pair<std::string, std::string>>& keys, const std::string& caption,
                   std::vector<std::string> notes = {}) {
    BarSpec spec;
    spec.title = title;
    spec.ylabel = ylabel;
    spec.notes = std::move(notes);
    for (const CaseData* c : cases) spec.categories.push_back(c->name + " (" + fmt(c->grade, 3) + ")");
    for (std::size_t k = 0; k < keys.size(); ++k) {
      BarSpec::Group g{keys[k].second, {}, palette(k)};
      for (const CaseData* c : cases) g.values.push_back(c->value(keys[k].first));
      spec.series.push_back(g);
    }
    out.push_back(sink.save(bar_chart(spec).image, name, title, caption));
  };
  const std::string cm = unit_text(cases.front()->unit("eoa_doppler"));
  const std::string pu = unit_text(cases.front()->unit("tpg_catheter_mean"));
  chart("eoa", "Effective orifice area by method", "EOA [" + cm + "] (planar width, full channel)",
        {{"eoa_doppler", "Doppler (continuity)"}, {"eoa_gorlin_vc", "Gorlin, catheter (VC) TPG"},
         {"eoa_gorlin_net", "Gorlin, net TPG"}, {"eoa_true_jet", "true jet area"}},
        "EOA by Doppler continuity, by Gorlin with the catheter (vena contracta) and the net gradient, and the true "
        "jet area at the vena contracta (summary.json quantities eoa_doppler, eoa_gorlin_vc, eoa_gorlin_net, "
        "eoa_true_jet), per case in grade order.");
  chart("tpg_mean", "Transvalvular pressure gradient, ejection mean", "TPG [" + pu + "]",
        {{"tpg_catheter_mean", "catheter p_V − p_VC"}, {"tpg_doppler_mean", "Doppler ρ/2 (V_VC² − V_V²)"},
         {"tpg_simplified_mean", "simplified 4 V_VC²"}, {"tpg_net_mean", "net p_V − p_A"}},
        "Mean gradients over ejection: catheter (V to vena contracta), Doppler (Bernoulli with V_V), simplified "
        "Doppler 4V² (drops V_V: biased at this scale, SPEC §4) and net (V to aorta, after recovery) "
        "(tpg_*_mean).");
  chart("tpg_peak", "Transvalvular pressure gradient, ejection peak", "TPG [" + pu + "]",
        {{"tpg_catheter_peak", "catheter p_V − p_VC"}, {"tpg_doppler_peak", "Doppler ρ/2 (V_VC² − V_V²)"},
         {"tpg_simplified_peak", "simplified 4 V_VC²"}, {"tpg_net_peak", "net p_V − p_A"}},
        "Peak gradients over ejection (tpg_*_peak).");
  chart("pressure_recovery", "Pressure recovery: simulated vs Garcia's theory", "pressure recovery [" + pu + "]",
        {{"pressure_recovery", "simulated TPG_VC − TPG_net"}, {"pressure_recovery_theory", "theory ρ V_VC² r (1 − r)"}},
        "Pressure recovery between the vena contracta and the aorta (pressure_recovery) against Garcia 2003's "
        "theory (pressure_recovery_theory).");
  chart("energy_loss", "Energy loss: estimates vs truth", "energy loss [" + pu + "]",
        {{"el_true", "true (energy flux V → A)"}, {"el_garcia", "Garcia, Doppler EOA"},
         {"el_garcia_true_jet", "Garcia, true jet area"}, {"tpg_net_mean", "net TPG (mean)"}},
        "True energy loss (el_true) against Garcia's estimate with the Doppler EOA (el_garcia) and with the true "
        "jet area (el_garcia_true_jet), with the mean net gradient for reference.");
  const std::string eu = unit_text(cases.front()->unit("dissipation_cycle"));
  chart("dissipation", "Dissipation over the last cycle: viscous, and with the stabilisations",
        "dissipation [" + eu + "] (half channel)",
        {{"dissipation_cycle", "viscous"}, {"dissipation_with_stabilisation_cycle", "viscous + stabilisations"}},
        "The viscous dissipation over the last cycle (dissipation_cycle) and the same plus what the pressure "
        "stabilisation and SUPG dissipate (dissipation_with_stabilisation_cycle). Both tend to the flow's "
        "dissipation as the mesh is refined; on the default study's meshes the first grows and the second falls, so "
        "the flow's lies between the two bars (measured, docs/validation.md \"The flow alone under a frozen motion\").");
  return out;
}

Image energy_balance(const CaseData& c, ImageSink& sink) {
  struct Term {
    const char* key;
    const char* label;
    int kind;  // 0 source, 1 outflow, 2 physical sink, 3 numerical sink, 4 change, 5 residual
  };
  static const Term terms[] = {{"inlet", "inlet ∫P_in", 0},       {"outlet", "outlet ∫P_out", 1},
                               {"viscous", "viscous ∫P_visc", 2}, {"valve", "valve ∫P_valve", 2},
                               {"time", "time ∫D_time", 3},       {"pstab", "pressure stab. ∫D_pstab", 3},
                               {"supg", "SUPG ∫D_supg", 3},       {"backflow", "backflow ∫D_backflow", 3},
                               {"structure", "structure ∫D_struct", 3}, {"clamp", "clamp losses ∫P_clamp", 3},
                               {"kinetic_change", "ΔE_k (fluid)", 4}, {"structure_change", "ΔE_s (leaflet)", 4},
                               {"residual", "residual", 5}};
  static const cv::Scalar kinds[] = {palette(0), palette(5), palette(1), palette(4), palette(3), {90, 90, 90}};
  if (!c.indices.contains("energy_cycle") || !c.indices["energy_cycle"].is_object())
    throw ReportError(c.indices_file.string() + ": no energy_cycle object");
  const Json& e = c.indices["energy_cycle"];
  HBarSpec spec;
  spec.size = {1000, 760};  // shown two per row on the index
  spec.title = "Energy balance, last cycle: " + c.name;
  spec.xlabel = "energy per unit depth [erg/cm]";
  for (const auto& t : terms) {
    spec.labels.push_back(t.label);
    spec.values.push_back(json_number(e, t.key, c.indices_file));
    spec.colors.push_back(kinds[t.kind]);
  }
  // BDF2's history energies (time.integrator bdf2; absent from older results, 0 with Euler).
  for (const auto& [key, label] : {std::pair{"history", "ΔE_h (BDF2 history, fluid)"},
                                   std::pair{"structure_history", "ΔE_sh (BDF2 history, leaflet)"}}) {
    if (!e.contains(key) || !e[key].is_number() || e[key].get<double>() == 0.0) continue;
    spec.labels.push_back(label);
    spec.values.push_back(e[key].get<double>());
    spec.colors.push_back(kinds[4]);
  }
  spec.legend = {{"input", kinds[0]}, {"outflow", kinds[1]}, {"physical sink", kinds[2]},
                 {"numerical sink", kinds[3]}, {"energy change", kinds[4]}, {"residual", kinds[5]}};
  const double visc = json_number(e, "viscous", c.indices_file);
  double num = 0;
  for (const char* k : {"time", "pstab", "supg", "backflow", "structure", "clamp"}) {
    const double v = json_number(e, k, c.indices_file);
    if (std::isfinite(v)) num += v;
  }
  if (std::isfinite(visc) && visc != 0)
    spec.notes.push_back("numerical / viscous = " + fmt(100 * num / visc, 3) + " %");
  return sink.save(hbar_chart(spec).image, c.name + "_energy", "energy balance of " + c.name,
                   "Every term of the energy balance over the last cycle (indices.json energy_cycle). The fluid: "
                   "inlet − outlet = viscous + valve + its numerical dissipation (time, pressure stabilisation, "
                   "SUPG, backflow) + ΔE_k (+ ΔE_h with BDF2) + residual; the leaflet: valve = structure + clamp "
                   "+ ΔE_s (+ ΔE_sh with BDF2).");
}

std::vector<SnapshotImages> case_snapshots(const CaseData& c, ImageSink& sink) {
  std::vector<SnapshotImages> out;
  // The snapshots of the last cycle (a run with a periodicity stop has them of several cycles).
  double last_cycle_begin = -INFINITY;
  if (c.indices.contains("last_cycle") && c.indices["last_cycle"].is_object())
    last_cycle_begin = json_number(c.indices["last_cycle"], "begin", c.indices_file) - 1e-9;
  // Snapshots requested only before the last cycle are all shown rather than none.
  if (std::none_of(c.snapshots.begin(), c.snapshots.end(),
                   [&](const auto& e) { return e.part == 0 && e.time >= last_cycle_begin; }))
    last_cycle_begin = -INFINITY;
  // Pair each fluid dataset with the leaflet dataset of the same time.
  int k = 0;
  for (const auto& e : c.snapshots) {
    if (e.part != 0 || e.time < last_cycle_begin) continue;
    const PvdEntry* leaf = nullptr;
    for (const auto& l : c.snapshots)
      if (l.part == 1 && l.time == e.time) leaf = &l;
    const TriMesh mesh = read_vtu(e.file);
    std::optional<Polyline> line;
    if (leaf) line = read_vtp(leaf->file);
    SnapshotImages s;
    s.time = e.time;
    SnapshotOptions o;
    o.title = c.name + ": pressure and velocity, t = " + fmt(e.time, 4) + " s";
    const std::string base = c.name + "_snap" + std::to_string(k);
    const std::string src = e.file.filename().string() + (leaf ? " + " + leaf->file.filename().string() : "");
    s.pressure = sink.save(render_snapshot(mesh, line ? &*line : nullptr, o, e.file).image, base + "_p",
                           o.title, "Pressure (colours) and velocity (arrows) at t = " + fmt(e.time, 4) +
                                        " s, mirrored about the axis; black: the leaflet (" + src + ").");
    o.field = SnapshotField::vorticity;
    o.arrows = false;
    o.title = c.name + ": vorticity, t = " + fmt(e.time, 4) + " s";
    s.vorticity = sink.save(render_snapshot(mesh, line ? &*line : nullptr, o, e.file).image, base + "_w", o.title,
                            "Vorticity at t = " + fmt(e.time, 4) + " s (" + src + "); purple clockwise, green "
                            "counter-clockwise; the mirrored half has the opposite sign.");
    out.push_back(std::move(s));
    ++k;
  }
  return out;
}

std::vector<Image> case_series(const CaseData& c, ImageSink& sink) {
  std::vector<Image> out;
  const auto* t = column_or_null(c, &StepRecord::t);
  if (!t) throw ReportError((c.dir / "series.csv").string() + ": no column 't'");
  auto plot = [&](const std::string& name, const std::string& title, const std::string& ylabel,
                  const std::vector<std::pair<double StepRecord::*, std::string>>& cols, const std::string& caption) {
    PlotSpec spec;
    spec.size = {900, 620};  // shown two per row
    spec.title = title;
    spec.xlabel = "t [s]";
    spec.ylabel = ylabel;
    spec.y_zero = true;
    std::size_t i = 0;
    for (const auto& [col, label] : cols) {
      const auto* y = column_or_null(c, col);
      if (!y) continue;
      spec.series.push_back({label, *t, *y, palette(i), line_style(i), Marker::none, 3, {}});
      ++i;
    }
    if (spec.series.empty()) return;
    out.push_back(sink.save(line_plot(spec).image, c.name + "_" + name, title, caption));
  };
  plot("theta", "Leaflet angle θ(t)", "θ [deg]", {{&StepRecord::theta, "θ"}},
       "Leaflet angle (series.csv theta): 90° closed, the opening stop at θ_block.");
  plot("flow", "Flow rates", "Q [cm²/s]", {{&StepRecord::Q_in, "Q_in (inlet)"}, {&StepRecord::Q_valve, "Q_valve (valve section)"}, {&StepRecord::Q_out, "Q_out (outlet)"}},
       "Flow rates of the half channel through the inlet, the valve section (one mesh size upstream of the hinge) and the outlet (series.csv).");
  plot("power", "Energy rates", "power [erg/(s·cm)]",
       {{&StepRecord::P_in, "P_in"}, {&StepRecord::P_out, "P_out"}, {&StepRecord::P_visc, "P_visc"},
        {&StepRecord::P_valve, "P_valve"}, {&StepRecord::D_pstab, "D_pstab"}, {&StepRecord::D_time, "D_time"}},
       "Energy rates of the fluid budget (series.csv): input, outflow, viscous dissipation, valve power, pressure "
       "stabilisation and time-discretisation dissipation.");
  // The body-fitted reference of a transient fixed-leaflet case beside the embedded solution.
  if (c.reference_series && c.reference_series->rows() > 1) {
    const CsvTable& ref = *c.reference_series;
    const auto* visc = column_or_null(c, &StepRecord::P_visc);
    const auto* pstab = column_or_null(c, &StepRecord::D_pstab);
    const auto* supg = column_or_null(c, &StepRecord::D_supg);
    std::vector<double> with_stabilisation;
    if (visc && pstab && supg)
      for (std::size_t k = 0; k < visc->size(); ++k) with_stabilisation.push_back((*visc)[k] + (*pstab)[k] + (*supg)[k]);
    using contract::ReferenceRecord;
    const std::tuple<const char*, const char*, const char*, double StepRecord::*, double ReferenceRecord::*> against[] = {
        {"reference_flow", "Inlet flow rate against the body-fitted reference", "Q [cm²/s]", &StepRecord::Q_in,
         &ReferenceRecord::Q},
        {"reference_moment", "Moment about the hinge against the body-fitted reference", "M [dyn]", &StepRecord::moment,
         &ReferenceRecord::M},
        {"reference_dissipation", "Viscous dissipation against the body-fitted reference", "power [erg/(s·cm)]",
         &StepRecord::P_visc, &ReferenceRecord::P_visc}};
    for (const auto& [name, title, ylabel, member, ref_member] : against) {
      const auto* y = column_or_null(c, member);
      if (!y) continue;
      PlotSpec spec;
      spec.size = {900, 620};
      spec.title = title;
      spec.xlabel = "t [s]";
      spec.ylabel = ylabel;
      spec.y_zero = true;
      spec.series.push_back({"embedded", *t, *y, palette(0), line_style(0), Marker::none, 3, {}});
      if (member == &StepRecord::P_visc && !with_stabilisation.empty())
        spec.series.push_back({"embedded + D_pstab + D_supg", *t, with_stabilisation, palette(2), line_style(2), Marker::none, 2, {}});
      spec.series.push_back({"body-fitted (P2/P1)", contract::column(ref, &ReferenceRecord::t),
                             contract::column(ref, ref_member), palette(1), line_style(1), Marker::none, 3, {}});
      out.push_back(sink.save(line_plot(spec).image, c.name + "_" + name, title,
                              std::string(title) + " (series.csv and reference_series.csv, half channel; reference.json "
                                                   "has the last cycle's gaps)."));
    }
  }
  // Section quantities along x at the peak-flow step (sections.csv): the true jet area and the
  // section-mean pressure, with the vena contracta and the V / A sections marked.
  if (c.sections && c.sections->rows() > 0) {
    const double tp = json_number(c.indices, "peak_flow_time", c.indices_file);
    const auto& ts = contract::column(*c.sections, &SectionRecord::t);
    double best = ts.front();
    for (double v : ts)
      if (std::isfinite(tp) && std::abs(v - tp) < std::abs(best - tp)) best = v;
    auto rows = rows_where(*c.sections, &SectionRecord::t, best, 0);
    const auto& xs = contract::column(*c.sections, &SectionRecord::x);
    std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return xs[a] < xs[b]; });
    std::vector<VLine> marks;
    const std::pair<const char*, const char*> named[] = {{"ventricle_x", "ventricle V"}, {"vena_contracta_x", "vena contracta"},
                                                         {"aorta_x", "aorta A"}};
    for (std::size_t k = 0; k < 3; ++k) {
      const double x = section(c, named[k].first);
      if (std::isfinite(x)) marks.push_back({x, named[k].second, palette(k + 1), k == 1 ? LineStyle::dotted : LineStyle::dashed});
    }
    for (const auto& [member, title, ylabel] :
         {std::tuple<double SectionRecord::*, const char*, const char*>{&SectionRecord::a_jet, "True jet area along x at peak flow", "A_jet [cm]"},
          {&SectionRecord::p_mean, "Section-mean pressure along x at peak flow", "p_mean [dyn/cm²]"}}) {
      const std::string col(contract::column_of(member));
      if (!c.sections->has(col)) continue;
      PlotSpec spec;
      spec.size = {900, 620};
      spec.title = title;
      spec.subtitle = {"t = " + fmt(best, 4) + " s (sections.csv, step nearest peak_flow_time)"};
      spec.xlabel = "x [cm]";
      spec.ylabel = ylabel;
      spec.vlines = marks;
      double lo = xs[rows.front()], hi = xs[rows.back()];
      for (const auto& m : marks) lo = std::min(lo, m.x), hi = std::max(hi, m.x);
      const double pad = 0.04 * (hi - lo > 0 ? hi - lo : 1.0);
      spec.xrange = std::make_pair(lo - pad, hi + pad);  // the V and A marks stay visible
      spec.series.push_back({std::string(col), pick(xs, rows), pick(c.sections->column(col), rows), palette(0), LineStyle::solid,
                             Marker::circle, 3, {}});
      out.push_back(sink.save(line_plot(spec).image, c.name + "_sections_" + col, title,
                              std::string(title) + ": every section of sections.csv at the peak-flow step; dashed: the "
                              "ventricle and aorta sections, dotted: the vena contracta (indices.json sections)."));
    }
  }
  // Profiles at V, VC, A (profiles.csv), told apart by x.
  if (c.profiles && c.profiles->rows() > 0) {
    PlotSpec spec;
    spec.size = {900, 620};
    spec.title = "Velocity profiles at peak ejection flow";
    spec.xlabel = "u_x [cm/s]";
    spec.ylabel = "y [cm]";
    const auto& x = contract::column(*c.profiles, &ProfileRecord::x);
    std::vector<double> xs;
    for (double v : x)
      if (std::find(xs.begin(), xs.end(), v) == xs.end()) xs.push_back(v);
    static const char* names[] = {"ventricle V", "vena contracta VC", "aorta A"};
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const auto rows = rows_where(*c.profiles, &ProfileRecord::x, xs[k], 0);
      spec.series.push_back({std::string(k < 3 ? names[k] : "section") + ", x = " + fmt(xs[k], 3) + " cm",
                             pick(contract::column(*c.profiles, &ProfileRecord::ux), rows),
                             pick(contract::column(*c.profiles, &ProfileRecord::y), rows), palette(k),
                             line_style(k), marker_kind(k), 3, {}});
    }
    out.push_back(sink.save(line_plot(spec).image, c.name + "_profiles", spec.title,
                            "Full-channel profiles of u_x at the sections V, VC and A at the peak-ejection-flow step "
                            "(profiles.csv)."));
  }
  return out;
}

}  // namespace reports

namespace reports {

namespace {

// The indices the mesh-ladder figure shows (the table has them all).
const std::vector<std::string>& ladder_keys() {
  // Eight: the palette's colours, so that no two series share one.
  static const std::vector<std::string> keys{"el_true",      "dissipation_cycle", "tpg_catheter_mean", "tpg_net_mean",
                                             "tpg_doppler_mean", "el_garcia",     "eoa_doppler",       "elco"};
  return keys;
}

}  // namespace

std::optional<Image> mesh_ladder(const CaseData& c, ImageSink& sink) {
  if (!c.entry.contains("convergence") || !c.entry["convergence"].is_object()) return std::nullopt;
  const Json& all = c.entry["convergence"];
  PlotSpec spec;
  spec.title = "Mesh ladder: " + c.name;
  spec.xlabel = "mesh size h [cm]";
  spec.ylabel = "change from the finest mesh's value [%]";
  spec.subtitle = {"each index on the case's mesh and its two companions (legend: how it converges);",
                   "at h = 0, dotted: Richardson's value (monotone ladders with an order in [0.5, 4])"};
  spec.y_zero = true;
  spec.legend_right = true;
  double h_max = 0;
  std::size_t slot = 0;
  for (const std::string& key : ladder_keys()) {
    if (!all.contains(key) || !all[key].is_object()) continue;
    const Json& l = all[key];
    // Read defensively: a malformed entry leaves its index out, never the report.
    const auto at = [&](const char* field, std::size_t k) { return json_element(l, field, k); };
    const double f1 = at("values", 0);
    if (!std::isfinite(f1) || f1 == 0) continue;  // no relative change from a zero or missing value
    std::vector<double> h, y;
    for (std::size_t k = 0; k < 3; ++k) {
      h.push_back(at("h", k));
      y.push_back(100.0 * (at("values", k) / f1 - 1.0));
      if (std::isfinite(h.back())) h_max = std::max(h_max, h.back());
    }
    Series s;
    s.label = key + " (" + l.value("behaviour", std::string("?")) + ")";
    s.x = h;
    s.y = y;
    s.color = palette(slot);
    s.line = line_style(slot);
    s.marker = marker_kind(slot);
    spec.series.push_back(s);
    if (l.contains("richardson") && l["richardson"].is_number()) {
      Series r;
      r.x = {0.0, h.front()};
      r.y = {100.0 * (l["richardson"].get<double>() / f1 - 1.0), 0.0};
      r.color = s.color;
      r.line = LineStyle::dotted;
      r.marker = s.marker;
      r.width = 2;
      spec.series.push_back(r);
    }
    ++slot;
  }
  if (spec.series.empty()) return std::nullopt;
  spec.xrange = std::pair{0.0, 1.05 * h_max};
  return sink.save(line_plot(spec).image, c.name + "_mesh_ladder", spec.title,
                   "Each index's value on the case's mesh and on its two coarser companions, relative to the finest "
                   "mesh's; dotted to h = 0: Richardson's extrapolation with the observed order (summary.json "
                   "cases[].convergence).");
}

}  // namespace reports
