#include "reports/pages.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "reports/html.hpp"
#include "contract/case_status.hpp"
#include "contract/escape.hpp"
#include "contract/quantities.hpp"

namespace reports {

namespace {

using contract::CaseStatus;

std::string esc(const std::string& s) { return contract::xml_escape(s); }
std::string status_name(const CaseData& c) { return std::string(contract::name(c.status)); }

std::string figure(const Image& im) {
  return "<figure><img src=\"" + esc(im.src) + "\" alt=\"" + esc(im.alt) + "\" loading=\"lazy\"><figcaption>" +
         esc(im.caption) + "</figcaption></figure>\n";
}

std::string grid(const std::vector<Image>& images) {
  std::string out = "<div class=\"grid\">\n";
  for (const auto& im : images) out += figure(im);
  return out + "</div>\n";
}

std::string case_link(const CaseData& c) { return "<a href=\"" + esc(c.name) + ".html\">" + esc(c.name) + "</a>"; }

const Json& severity_of(const CaseData& c) {
  static const Json empty = Json::object();
  if (c.entry.contains("severity") && c.entry["severity"].is_object()) return c.entry["severity"];
  if (c.indices.is_object() && c.indices.contains("severity") && c.indices["severity"].is_object()) return c.indices["severity"];
  return empty;
}

const Json& quality_of(const CaseData& c) {
  static const Json empty = Json::object();
  if (c.entry.contains("quality") && c.entry["quality"].is_object() && !c.entry["quality"].empty()) return c.entry["quality"];
  if (c.indices.is_object() && c.indices.contains("quality") && c.indices["quality"].is_object()) return c.indices["quality"];
  return empty;
}

std::string text_of(const Json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) return "";
  if (j[key].is_string()) return j[key].get<std::string>();
  if (j[key].is_null()) return "";
  return j[key].dump();
}

double num_of(const Json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nan("");
  return j[key].get<double>();
}

// summary.json "agreement": does each index track el_true over the study and within its slices?
std::string agreement_section(const Json& summary) {
  if (!summary.contains("agreement") || !summary["agreement"].is_object()) return {};
  const Json& a = summary["agreement"];
  if (!a.contains("factors") || !a["factors"].is_array() || a["factors"].empty() || !a.contains("indices") ||
      !a["indices"].is_array() || a["indices"].empty())
    return {};
  std::string factors;
  for (const Json& f : a["factors"]) factors += (factors.empty() ? "" : ", ") + ("<code>" + esc(text_of(f, "path")) + "</code>");
  std::string b = "<h2 id=\"agreement\">Agreement with the truth</h2>\n<p>Over the graded cases (factors: " + factors +
                  "): the rank correlations of each index with <code>el_true</code>, the case pairs the truth "
                  "separates (beyond the " + html_number(100 * num_of(a, "tie_tolerance"), 2) + " % tie tolerance) "
                  "that the index orders the other way, how many of those lie beyond the error bars, the r² of the "
                  "fitted line, and the slice (one value of one factor) where the index misorders most. From "
                  "summary.json <code>agreement</code>.</p>\n";
  b += "<div class=\"table-wrap\"><table>\n<tr><th>index</th><th>expected</th><th>cases</th><th>Spearman</th>"
       "<th>Kendall τ<sub>b</sub></th><th>discordant pairs</th><th>beyond error bars</th><th>r²</th>"
       "<th>worst slice</th></tr>\n";
  std::string lists;
  for (const Json& e : a["indices"]) {
    if (!e.is_object() || !e.contains("overall")) continue;
    const Json& o = e["overall"];
    const int discordant = o.value("discordant", 0), pairs = o.value("pairs", 0);
    std::string worst = "—";
    double worst_fraction = 0;
    if (e.contains("slices") && e["slices"].is_array())
      for (const Json& sl : e["slices"]) {
        const double f = num_of(sl, "discordant_fraction");
        if (std::isfinite(f) && f > worst_fraction) {
          worst_fraction = f;
          worst = esc(text_of(sl, "factor")) + " = " + esc(sl.contains("value") ? sl["value"].dump() : "") + ": " +
                  std::to_string(sl.value("discordant", 0)) + " / " + std::to_string(sl.value("pairs", 0));
        }
      }
    const double r2 = o.contains("fit") && o["fit"].is_object() ? num_of(o["fit"], "r2") : std::nan("");
    b += "<tr><td><code>" + esc(text_of(e, "quantity")) + "</code></td><td>" + esc(text_of(e, "expected")) +
         "</td><td class=\"num\">" + std::to_string(o.value("n", 0)) + "</td><td class=\"num\">" +
         html_number(num_of(o, "spearman"), 3) + "</td><td class=\"num\">" + html_number(num_of(o, "kendall"), 3) +
         "</td><td class=\"num " + (discordant ? "bad" : "good") + "\">" + std::to_string(discordant) + " / " +
         std::to_string(pairs) + "</td><td class=\"num\">" + std::to_string(o.value("discordant_beyond_uncertainty", 0)) +
         "</td><td class=\"num\">" + html_number(r2, 3) + "</td><td>" + worst + "</td></tr>\n";
    if (discordant && o.contains("discordant_pairs") && o["discordant_pairs"].is_array()) {
      lists += "<details><summary><code>" + esc(text_of(e, "quantity")) + "</code>: " + std::to_string(discordant) +
               " discordant pairs</summary><ul>\n";
      for (const Json& p : o["discordant_pairs"]) {
        if (!p.is_object() || !p.contains("cases") || p["cases"].size() != 2) continue;
        auto num = [&](const char* k, int i) {
          return p.contains(k) && p[k].is_array() && p[k].size() == 2 && p[k][i].is_number() ? p[k][i].get<double>() : std::nan("");
        };
        lists += "<li>" + esc(p["cases"][0].get<std::string>()) + " (el_true " + html_number(num("el_true", 0), 4) +
                 ", index " + html_number(num("index", 0), 4) + ") vs " + esc(p["cases"][1].get<std::string>()) +
                 " (el_true " + html_number(num("el_true", 1), 4) + ", index " + html_number(num("index", 1), 4) + ")" +
                 (p.value("beyond_uncertainty", true) ? "" : " <span class=\"muted\">(within the error bars)</span>") +
                 "</li>\n";
      }
      if (discordant > static_cast<int>(o["discordant_pairs"].size()))
        lists += "<li class=\"muted\">… the first " + std::to_string(o["discordant_pairs"].size()) + " are listed</li>\n";
      lists += "</ul></details>\n";
    }
  }
  return b + "</table></div>\n" + lists;
}

// summary.json "findings": the known clinical effects, where the sweep can show them.
std::string findings_section(const Json& summary) {
  if (!summary.contains("findings") || !summary["findings"].is_object()) return {};
  std::string items;
  for (const auto& [key, f] : summary["findings"].items()) {
    if (!f.is_object()) continue;
    items += "<li><strong>" + esc(text_of(f, "question")) + "</strong> ";
    if (!f.value("applicable", false)) {
      items += "<span class=\"muted\">not applicable: " + esc(text_of(f, "reason")) + "</span></li>\n";
      continue;
    }
    const bool holds = f.value("holds", false);
    items += std::string("<span class=\"") + (holds ? "good" : "bad") + "\">" + (holds ? "yes" : "no") + "</span>: ";
    if (key == "pressure_recovery")
      items += std::to_string(f.value("groups_holding", 0)) + " of " + std::to_string(f.value("groups_checked", 0)) +
               " slices show Doppler − net growing as the aorta narrows.";
    else if (key == "gorlin_flow")
      items += "median spread over the flow levels " + html_number(100 * num_of(f, "median_gorlin_spread"), 3) +
               " % for the Gorlin area against " + html_number(100 * num_of(f, "median_true_jet_spread"), 3) +
               " % for the true jet area; the Gorlin area grows with the flow in " +
               std::to_string(f.value("groups_gorlin_increasing_with_flow", 0)) + " of " +
               std::to_string(f.value("groups_checked", 0)) + " slices.";
    else if (key == "elco_aorta")
      items += "Kendall τ_b with el_true " + html_number(num_of(f, "kendall_elco"), 3) + " for ELCo, " +
               html_number(num_of(f, "kendall_eoa_doppler"), 3) + " for the Doppler EOA; discordant pairs " +
               std::to_string(f.value("discordant_elco", 0)) + " and " + std::to_string(f.value("discordant_eoa_doppler", 0)) +
               " of " + std::to_string(f.value("pairs", 0)) + ".";
    items += "</li>\n";
  }
  if (items.empty()) return {};
  return "<h2 id=\"findings\">Known clinical effects</h2>\n<p>Checked on this study where it varies the factor "
         "each needs (summary.json <code>findings</code>, docs/results.md).</p>\n<ul>\n" + items + "</ul>\n";
}

// "n/a" (and the like) means the class was not applied.
bool not_applied(const std::string& cls) {
  std::string l = cls;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return l.empty() || l == "n/a" || l == "na" || l == "none" || l == "not applicable";
}

std::string severity_cell(const Json& sev, const std::string& which) {
  if (!sev.contains(which) || !sev[which].is_object()) return "<td class=\"muted\">n/a (not reported)</td>";
  const std::string cls = text_of(sev[which], "class"), reason = text_of(sev[which], "reason");
  if (not_applied(cls)) return "<td>n/a<br><small>" + esc(reason) + "</small></td>";
  return "<td><strong>" + esc(cls) + "</strong>" + (reason.empty() ? "" : "<br><small>" + esc(reason) + "</small>") + "</td>";
}

std::vector<std::string> quantity_keys(const StudyData& study) {
  std::vector<std::string> keys;
  for (const auto& q : contract::kQuantities) keys.emplace_back(q.key);
  for (const auto& c : study.cases) {  // keys the study writes beyond the documented list
    if (!c.complete() || !c.indices.contains("quantities") || !c.indices["quantities"].is_object()) continue;
    for (const auto& [k, v] : c.indices["quantities"].items())
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  return keys;
}

std::string quality_rows(const std::vector<const CaseData*>& cases, bool link) {
  std::string h = "<div class=\"table-wrap\"><table>\n<tr><th>case</th><th>leakage max<br><small>S(p,p)/(p_in Q_in)</small></th>"
                  "<th>energy residual max</th><th>coupling iterations<br><small>max / mean</small></th>"
                  "<th>multiplier condition max</th><th>periodicity<br><small>&int;P<sub>visc</sub> dt, last cycle vs the one before</small></th><th>aorta plateau</th><th>warnings</th></tr>\n";
  for (const CaseData* c : cases) {
    const Json& q = quality_of(*c);
    h += "<tr><td>" + (link ? case_link(*c) : esc(c->name)) + "</td>";
    h += "<td class=\"num\">" + html_number(num_of(q, "leakage_max")) + "</td>";
    h += "<td class=\"num\">" + html_number(num_of(q, "energy_residual_max")) + "</td>";
    h += "<td class=\"num\">" + html_number(num_of(q, "coupling_iterations_max")) + " / " +
         html_number(num_of(q, "coupling_iterations_mean"), 3) + "</td>";
    h += "<td class=\"num\">" + html_number(num_of(q, "multiplier_condition_max")) + "</td>";
    // The dissipation's change from the cycle before and from the one two before (an alternating
    // response), and the period a periodicity stop found (2: the indices are two cycles' mean).
    h += "<td class=\"num\">" + html_number(num_of(q, "periodicity"));
    if (std::isfinite(num_of(q, "periodicity_two_apart")))
      h += "<br><small>two apart: " + html_number(num_of(q, "periodicity_two_apart")) + "</small>";
    if (num_of(q, "period_cycles") == 2) h += "<br><strong>period of 2 cycles</strong>";
    if (q.contains("periodic") && q["periodic"].is_boolean() && !q["periodic"].get<bool>())
      h += "<br><strong>not periodic by time.cycles</strong>";
    if (num_of(q, "averaged_cycles") > 1)
      h += "<br><small>indices: the mean of " + html_number(num_of(q, "averaged_cycles")) + " cycles</small>";
    h += "</td>";
    if (q.contains("aorta_plateau") && q["aorta_plateau"].is_object()) {
      const bool ok = q["aorta_plateau"].value("ok", false);
      h += std::string("<td class=\"") + (ok ? "good" : "warn") + "\">" + (ok ? "ok" : "<strong>warning</strong>") +
           "<br><small>" + esc(text_of(q["aorta_plateau"], "message")) + "</small></td>";
    } else {
      h += "<td class=\"muted\">n/a</td>";
    }
    std::string w;
    if (q.contains("warnings") && q["warnings"].is_array())
      for (const auto& s : q["warnings"]) w += "<li>" + esc(s.is_string() ? s.get<std::string>() : s.dump()) + "</li>";
    h += w.empty() ? "<td class=\"good\">none</td>" : "<td class=\"warn\"><ul class=\"flags\">" + w + "</ul></td>";
    h += "</tr>\n";
  }
  return h + "</table></div>\n";
}

std::string scale_note(const StudyData& study) {
  std::set<std::string> reasons;
  int applied = 0, total = 0;
  for (const auto& c : study.cases) {
    if (!c.complete()) continue;
    const Json& sev = severity_of(c);
    for (const char* k : {"tpg", "eoa"}) {
      if (!sev.contains(k) || !sev[k].is_object()) continue;
      ++total;
      if (not_applied(text_of(sev[k], "class"))) {
        const std::string r = text_of(sev[k], "reason");
        if (!r.empty()) reasons.insert(r);
      } else {
        ++applied;
      }
    }
  }
  if (total == 0) return "";
  if (reasons.empty())
    return "<div class=\"note\">Severity classes (TPG, EOA) are applied to " + std::to_string(applied) + " of " +
           std::to_string(total) + " case indices (indices.json severity).</div>\n";
  std::string h = "<div class=\"warn\"><strong>Clinical thresholds.</strong> Severity classes were not applied to " +
                  std::to_string(total - applied) + " of " + std::to_string(total) +
                  " case indices; the study gives the reason (indices.json severity):<ul>";
  for (const auto& r : reasons) h += "<li>" + esc(r) + "</li>";
  return h + "</ul>Read the rankings, ratios and dimensionless forms instead, and the scale-free classes (velocity "
             "ratio V_V/V_VC and true EOA / A_V; EACVI/ASE 2017 bands: mild &gt; 0.50, moderate 0.25–0.50, severe "
             "&lt; 0.25), which apply at any scale.</div>\n";
}

}  // namespace

// Each index's mesh ladder across the cases that have one (uncertainty.levels 3): how it
// converges, its observed order and its error bar relative to its value; "" when none has.
std::string ladder_overview(const StudyData& study) {
  std::vector<const CaseData*> cases;
  for (const auto& c : study.cases)
    if (c.entry.contains("convergence") && c.entry["convergence"].is_object()) cases.push_back(&c);
  if (cases.empty()) return "";
  std::string b = "<h2 id=\"convergence\">Mesh convergence</h2>\n<p>Each case on its mesh and its two coarser "
                  "companions: how the index converges, its observed order p and its error bar relative to the finest "
                  "value (Roy's rule; the case pages have the values, Richardson's and the ladder figure). Source: "
                  "summary.json <code>cases[].convergence</code>.</p>\n<div class=\"table-wrap\"><table>\n<tr><th>quantity</th>";
  for (const CaseData* c : cases) b += "<th>" + case_link(*c) + "</th>";
  b += "</tr>\n";
  for (const auto& q : contract::kQuantities) {
    const std::string key(q.key);
    bool any = false;
    for (const CaseData* c : cases) any = any || c->entry["convergence"].contains(key);
    if (!any) continue;
    b += "<tr><td><code>" + esc(key) + "</code></td>";
    for (const CaseData* c : cases) {
      if (!c->entry["convergence"].contains(key)) {
        b += "<td class=\"muted\">n/a</td>";
        continue;
      }
      const Json& l = c->entry["convergence"][key];
      const std::string behaviour = text_of(l, "behaviour");
      const double f1 = json_element(l, "values", 0);
      const double rel = 100 * num_of(l, "uncertainty") / std::abs(f1);
      // Highlighted: no credible order (no Richardson value), whatever the behaviour's name.
      const bool credible = l.contains("richardson") && l["richardson"].is_number();
      b += std::string("<td class=\"") + (credible ? "num" : "num warn") + "\">" + esc(behaviour) +
           (behaviour == "monotone" || behaviour == "diverging" ? ", p = " + html_number(num_of(l, "observed_order"), 2) : "") +
           "<br>±" + html_number(rel, 3) + " %</td>";
    }
    b += "</tr>\n";
  }
  return b + "</table></div>\n";
}

std::string index_page(const StudyData& study, const StudyFigures& figures, const std::string& generated) {
  std::string b;
  b += "<h1>Study report: " + esc(study.name) + "</h1>\n";
  b += "<p class=\"lead\">" + esc(study.description) + "</p>\n";
  b += "<p class=\"muted\">Protocol file <code>" + esc(study.protocol_file) + "</code> · code version <code>" +
       esc(study.code_version) + "</code> · " + esc(generated) + "</p>\n";
  b += "<nav><a href=\"#cases\">Cases</a><a href=\"#indices\">Indices</a>" +
       std::string(std::any_of(study.cases.begin(), study.cases.end(),
                               [](const CaseData& c) {
                                 return c.entry.contains("convergence") && c.entry["convergence"].is_object();
                               })
                       ? "<a href=\"#convergence\">Mesh convergence</a>"
                       : "") +
       "<a href=\"#quality\">Quality</a>"
       "<a href=\"#rankings\">Rankings</a><a href=\"#fig5\">Fig. 5</a><a href=\"#fig6\">Fig. 6</a>"
       "<a href=\"#truth\">Index vs truth</a><a href=\"#compare\">Comparisons</a><a href=\"#energy\">Energy</a>"
       "<a href=\"#snapshots\">Snapshots</a></nav>\n";
  b += scale_note(study);

  // Guard verdict first: it is the study's answer.
  if (study.summary.contains("guard") && study.summary["guard"].is_object()) {
    const Json& g = study.summary["guard"];
    const bool passed = g.value("passed", false);
    b += std::string("<div class=\"") + (passed ? "good" : "bad") + "\"><strong>Ranking guard: " +
         (passed ? "passed" : "FAILED") + ".</strong>";
    if (g.contains("broken") && g["broken"].is_array() && !g["broken"].empty()) {
      b += " Broken:<ul>";
      for (const auto& s : g["broken"]) b += "<li>" + esc(s.is_string() ? s.get<std::string>() : s.dump()) + "</li>";
      b += "</ul>";
    }
    b += "</div>\n";
  }

  b += "<h2 id=\"cases\">Cases</h2>\n<div class=\"table-wrap\"><table>\n<tr><th>case</th><th>grade</th><th>status</th>"
       "<th>runtime [s]</th><th>steps</th><th>warnings</th></tr>\n";
  for (const auto& c : study.cases) {
    const Json& q = quality_of(c);
    const std::size_t nw = q.contains("warnings") && q["warnings"].is_array() ? q["warnings"].size() : 0;
    const std::string cls = c.status == CaseStatus::complete ? "good" : (c.status == CaseStatus::failed ? "bad" : "warn");
    b += "<tr><td>" + case_link(c) + "</td><td class=\"num\">" + html_number(c.grade) + "</td><td class=\"" + cls +
         "\">" + esc(status_name(c)) + (c.reason.empty() ? "" : "<br><small>" + esc(c.reason) + "</small>") + "</td>";
    b += "<td class=\"num\">" + html_number(c.runtime_s) + "</td><td class=\"num\">" +
         html_number(num_of(c.status_json, "steps"), 8) + "</td>";
    b += nw ? "<td class=\"warn\">" + std::to_string(nw) + "</td>" : "<td>" + std::string(c.complete() ? "0" : "—") + "</td>";
    b += "</tr>\n";
  }
  b += "</table></div>\n";

  // Every index per case.
  std::vector<const CaseData*> cols;
  for (const auto& c : study.cases) cols.push_back(&c);
  b += "<h2 id=\"indices\">Indices per case</h2>\n<p>Simulation values in CGS (planar: widths and flow rates of the "
       "full channel per unit depth); below each, in grey, the clinical value (areas mapped by area fraction to the "
       "nominal aortic area); ± the grid-convergence error bar where a companion run gives one. Source: summary.json "
       "<code>cases[].quantities</code> / <code>clinical</code> / <code>uncertainty</code>.</p>\n";
  b += "<div class=\"table-wrap\"><table>\n<tr><th>quantity</th><th>unit<br><small>clinical</small></th>";
  for (const CaseData* c : cols) b += "<th>" + case_link(*c) + "<br><small>grade " + html_number(c->grade) + "</small></th>";
  b += "</tr>\n";
  std::string group;
  const CaseData* first_complete = nullptr;
  for (const CaseData* c : cols)
    if (c->complete() && !first_complete) first_complete = c;
  for (const std::string& key : quantity_keys(study)) {
    const contract::QuantityInfo* info = contract::find_quantity(key);
    const std::string g = info ? std::string(info->group) : "other";
    if (g != group) {
      group = g;
      b += "<tr class=\"group\"><th colspan=\"" + std::to_string(cols.size() + 2) + "\">" + esc(group) + "</th></tr>\n";
    }
    const std::string unit = first_complete ? first_complete->unit(key) : (info ? std::string(info->unit) : "");
    const std::string cunit = first_complete ? first_complete->clinical_unit(key) : (info ? std::string(info->clinical) : "");
    b += "<tr><td><code>" + esc(key) + "</code>" + (info ? "<br><small>" + esc(std::string(info->label)) + "</small>" : "") +
         "</td><td>" + pretty_unit(unit) + (cunit.empty() ? "" : "<br><small>" + pretty_unit(cunit) + "</small>") + "</td>";
    for (const CaseData* c : cols) {
      if (!c->complete()) {
        b += "<td class=\"muted\">—</td>";
        continue;
      }
      const double cl = c->clinical(key), u = c->uncertainty(key);
      // The error bar from the companion run (summary.json cases[].uncertainty), when there is one.
      b += "<td class=\"num\">" + html_number(c->value(key)) +
           (std::isfinite(u) ? " <small>± " + html_number(u) + "</small>" : std::string()) +
           (cunit.empty() ? "" : "<br><small>" + html_number(cl) + "</small>") + "</td>";
    }
    b += "</tr>\n";
  }
  b += "<tr class=\"group\"><th colspan=\"" + std::to_string(cols.size() + 2) + "\">severity class (or n/a and why)</th></tr>\n";
  const std::pair<const char*, const char*> classes[] = {{"tpg", "TPG severity"},
                                                         {"eoa", "EOA severity"},
                                                         {"dvi", "velocity ratio V_V/V_VC (scale-free)"},
                                                         {"eoa_ratio", "true EOA / A_V (scale-free)"}};
  for (const auto& [k, label] : classes) {
    b += std::string("<tr><td>") + label + "</td><td></td>";
    for (const CaseData* c : cols) b += c->complete() ? severity_cell(severity_of(*c), k) : "<td class=\"muted\">—</td>";
    b += "</tr>\n";
  }
  b += "</table></div>\n";

  b += ladder_overview(study);
  b += "<h2 id=\"quality\">Quality flags</h2>\n<p>From summary.json <code>cases[].quality</code> (indices.json "
       "<code>quality</code>); warnings are highlighted.</p>\n";
  std::vector<const CaseData*> complete;
  for (const auto& c : study.cases)
    if (c.complete()) complete.push_back(&c);
  b += quality_rows(complete, true);

  b += "<h2 id=\"rankings\">Ranking verdicts</h2>\n<p>Does each index order the grades like the truth? From summary.json "
       "<code>rankings</code>: expected direction with the grade, whether the values are monotone beyond the tie "
       "tolerance, the adjacent grade pairs that break the order, and the Spearman rank correlation with "
       "<code>el_true</code> over the complete cases.</p>\n";
  if (study.summary.contains("rankings") && study.summary["rankings"].is_array()) {
    b += "<div class=\"table-wrap\"><table>\n<tr><th>quantity</th><th>expected</th><th>monotone</th><th>broken pairs</th>"
         "<th>Spearman with el_true</th><th>values by grade</th></tr>\n";
    for (const Json& r : study.summary["rankings"]) {
      if (!r.is_object()) continue;
      const bool mono = r.value("monotone", false), gated = r.value("gate", true);
      std::string broken;
      if (r.contains("broken") && r["broken"].is_array())
        for (const auto& s : r["broken"]) broken += (broken.empty() ? "" : "<br>") + esc(s.is_string() ? s.get<std::string>() : s.dump());
      if (r.contains("within_uncertainty") && r["within_uncertainty"].is_array())
        for (const auto& s : r["within_uncertainty"])
          broken += (broken.empty() ? "" : "<br>") + std::string("<span class=\"muted\">within uncertainty: ") +
                    esc(s.is_string() ? s.get<std::string>() : s.dump()) + "</span>";
      std::string values;
      if (r.contains("values") && r["values"].is_array() && r.contains("grades") && r["grades"].is_array())
        for (std::size_t i = 0; i < r["values"].size() && i < r["grades"].size(); ++i)
          values += (values.empty() ? "" : "<br>") + html_number(r["grades"][i].is_number() ? r["grades"][i].get<double>() : std::nan("")) +
                    ": " + html_number(r["values"][i].is_number() ? r["values"][i].get<double>() : std::nan(""));
      const std::string slice = r.contains("slice") && r["slice"].is_string() ? r["slice"].get<std::string>() : "";
      b += "<tr><td><code>" + esc(text_of(r, "quantity")) + "</code>" +
           (slice.empty() ? std::string() : "<br><span class=\"muted\">" + esc(slice) + "</span>") + "</td><td>" +
           esc(text_of(r, "expected")) +
           "</td><td class=\"" + (mono ? "good" : "bad") + "\">" + (mono ? "yes" : gated ? "<strong>no</strong>" : "no (not gated)") + "</td><td>" +
           (broken.empty() ? "—" : broken) + "</td><td class=\"num\">" + html_number(num_of(r, "spearman_el_true"), 3) +
           "</td><td class=\"num\">" + (values.empty() ? "—" : values) + "</td></tr>\n";
    }
    b += "</table></div>\n";
  } else {
    b += "<p class=\"muted\">summary.json has no rankings.</p>\n";
  }

  b += agreement_section(study.summary);
  b += findings_section(study.summary);
  b += "<h2 id=\"fig5\">Time series of all cases (paper Fig. 5)</h2>\n" + grid(figures.fig5);
  b += "<h2 id=\"fig6\">Pressure along the axis (paper Fig. 6)</h2>\n";
  b += figures.has_fig6 ? figure(figures.fig6) : "<p class=\"muted\">No complete case.</p>\n";
  b += "<h2 id=\"truth\">Each index against the true energy loss</h2>\n<p>One panel per quantity, the complete "
       "cases as markers; the box gives the Spearman rank correlation with <code>el_true</code> (from summary.json "
       "rankings when the quantity is ranked, else computed here).</p>\n" + grid(figures.truth);
  b += "<h2 id=\"compare\">Estimates side by side</h2>\n";
  if (const std::size_t n = study.complete_by_grade().size(); n > kMaxBarCases)
    b += "<p class=\"muted\">The grouped bars of the estimates are drawn for at most " + std::to_string(kMaxBarCases) +
         " cases; this study has " + std::to_string(n) +
         ": their values are in the panels against the truth above and in the table of indices.</p>\n";
  for (const auto& im : figures.bars) b += figure(im);
  b += "<h2 id=\"energy\">Energy balance over the last cycle</h2>\n";
  {
    std::vector<Image> ims;
    for (const auto& [name, im] : figures.energy) ims.push_back(im);
    b += grid(ims);
  }
  b += "<h2 id=\"snapshots\">Field snapshots at the Fig. 6 time</h2>\n";
  for (const auto& [name, im] : figures.snapshots) b += figure(im);
  std::string missing;  // cases whose fields.pvd or some of its files are not in their folder
  for (const auto& c : study.cases)
    if (!c.snapshot_note.empty()) missing += (missing.empty() ? "" : ", ") + case_link(c);
  if (!missing.empty())
    b += "<div class=\"warn\">Field snapshots missing, so not all shown, for: " + missing +
         " (each case page says which).</div>\n";
  b += "<h2>Case pages</h2>\n<ul>";
  for (const auto& c : study.cases) b += "<li>" + case_link(c) + " — " + esc(status_name(c)) + "</li>";
  b += "</ul>\n";
  return html_page("Study report: " + study.name, b);
}

// The case's mesh ladder (summary.json cases[].convergence): the figure and, per index, the
// three values, how they converge, the observed order, Richardson's value and the error bar.
std::string ladder_section(const CaseData& c, const CaseFigures& f) {
  if (!c.entry.contains("convergence") || !c.entry["convergence"].is_object()) return "";
  const Json& all = c.entry["convergence"];
  std::string b = "<h2 id=\"convergence\">Mesh convergence</h2>\n<p>The case on its mesh and on its two coarser "
                  "companions (<code>uncertainty.levels</code> 3), the differences e21 (fine pair) and e32. "
                  "<em>monotone</em>: they keep their sign and shrink, with the observed order p; error bar by Roy's "
                  "rule, Fs |e21| / (r^p' − 1): Fs = 1.25 and p' the formal order when p is within 10 % of it, else Fs "
                  "the protocol's safety factor (at least 1.25) and p' = p clipped to [0.5, formal]. "
                  "<em>oscillatory</em> (the differences change sign), <em>diverging</em> (they grow: the negative p "
                  "is shown, not used) and monotone ladders with p &gt; 4 get Fs max(|e21|, |e32|) / (r^formal − 1). "
                  "Richardson's value only for 0.5 ≤ p ≤ 4. Source: summary.json <code>cases[].convergence</code>.</p>\n";
  if (f.ladder) b += figure(*f.ladder);
  // The meshes' sizes, from any entry (they are the case's and its companions').
  std::string sizes[3] = {"h", "h r", "h r²"};
  for (const auto& [key, l] : all.items())
    if (l.is_object() && l.contains("h") && l["h"].is_array() && l["h"].size() == 3)
      for (std::size_t k = 0; k < 3; ++k) sizes[k] = "h = " + html_number(json_element(l, "h", k));
  b += "<div class=\"table-wrap\"><table>\n<tr><th>quantity</th><th>" + sizes[0] + "</th><th>" + sizes[1] + "</th><th>" +
       sizes[2] + "</th><th>behaviour</th><th>observed order</th><th>Richardson</th><th>error bar</th><th>bar / value</th>"
       "<th>Fs, order used</th></tr>\n";
  // In the report's order of the quantities, then any other key.
  std::vector<std::string> keys;
  for (const auto& q : contract::kQuantities)
    if (all.contains(std::string(q.key))) keys.emplace_back(q.key);
  for (const auto& [key, l] : all.items())
    if (!contract::find_quantity(key)) keys.push_back(key);
  for (const std::string& key : keys) {
    const Json& l = all[key];
    if (!l.is_object()) continue;
    const auto at = [&](const char* field, std::size_t k) { return json_element(l, field, k); };
    const double f1 = at("values", 0), u = num_of(l, "uncertainty");
    b += "<tr><td><code>" + esc(key) + "</code></td><td class=\"num\">" + html_number(f1) + "</td><td class=\"num\">" +
         html_number(at("values", 1)) + "</td><td class=\"num\">" + html_number(at("values", 2)) + "</td><td>" +
         esc(text_of(l, "behaviour")) + "</td><td class=\"num\">" + html_number(num_of(l, "observed_order"), 3) +
         "</td><td class=\"num\">" + html_number(num_of(l, "richardson")) + "</td><td class=\"num\">±" +
         html_number(u, 3) + "</td><td class=\"num\">" + html_number(100 * u / std::abs(f1), 3) +
         " %</td><td class=\"num\">" + html_number(num_of(l, "safety_factor_used"), 3) + ", " +
         html_number(num_of(l, "order_used"), 3) + "</td></tr>\n";
  }
  return b + "</table></div>\n";
}

std::string case_page(const StudyData& study, const CaseData& c, const CaseFigures& f,
                      const std::vector<Image>& study_fig5) {
  std::string b;
  b += "<nav><a href=\"index.html\">← study " + esc(study.name) + "</a></nav>\n";
  b += "<h1>Case " + esc(c.name) + "</h1>\n";
  b += "<p class=\"lead\">grade " + html_number(c.grade) + " · status <strong>" + esc(status_name(c)) + "</strong> · runtime " +
       html_number(c.runtime_s) + " s · steps " + html_number(num_of(c.status_json, "steps"), 8) + "</p>\n";
  if (!c.complete()) {
    const std::string reason = !c.reason.empty() ? c.reason : text_of(c.status_json, "reason");
    b += std::string("<div class=\"") + (c.status == CaseStatus::failed ? "bad" : "warn") + "\"><strong>This case is " +
         esc(status_name(c)) + ".</strong> " + (reason.empty() ? "No reason was recorded." : "Reason: " + esc(reason)) +
         "<br>It has no indices; it is left out of the rankings and comparisons.</div>\n";
  }
  if (c.case_json.is_object() && c.case_json.contains("config"))
    b += "<details><summary>Resolved configuration (case.json, hash <code>" + esc(text_of(c.case_json, "config_hash")) +
         "</code>)</summary><pre>" + esc(c.case_json["config"].dump(2)) + "</pre></details>\n";
  if (!c.complete()) return html_page("Case " + c.name, b + "<p><a href=\"index.html\">Back to the study</a></p>\n");

  b += "<nav><a href=\"#snapshots\">Snapshots</a><a href=\"#series\">Time series</a><a href=\"#axis\">Axis</a>"
       "<a href=\"#energy\">Energy</a><a href=\"#indices\">Indices</a>" +
       std::string(c.entry.contains("convergence") && c.entry["convergence"].is_object()
                       ? "<a href=\"#convergence\">Mesh convergence</a>"
                       : "") +
       "<a href=\"#quality\">Quality</a></nav>\n";
  const Json& ix = c.indices;
  auto span = [&](const char* key) {
    if (!ix.contains(key) || !ix[key].is_object()) return std::string("n/a");
    return html_number(num_of(ix[key], "begin")) + " – " + html_number(num_of(ix[key], "end")) + " s";
  };
  b += "<p>Last cycle " + span("last_cycle") + " · ejection " + span("ejection") + " · peak flow at t = " +
       html_number(num_of(ix, "peak_flow_time")) + " s</p>\n";
  if (ix.contains("sections") && ix["sections"].is_object()) {
    b += "<p>Sections [cm]: ";
    for (const auto& [k, v] : ix["sections"].items())
      b += "<code>" + esc(k) + "</code> = " + html_number(v.is_number() ? v.get<double>() : std::nan("")) + " ";
    b += "</p>\n";
  }

  b += "<h2 id=\"snapshots\">Field snapshots</h2>\n";
  if (!c.snapshot_note.empty()) b += "<div class=\"warn\">" + esc(c.snapshot_note) + "</div>\n";
  if (f.snapshots.empty() && c.snapshot_note.empty()) b += "<p class=\"muted\">fields.pvd lists no snapshot.</p>\n";
  for (const auto& s : f.snapshots) {
    b += "<h3>t = " + html_number(s.time) + " s</h3>\n";
    b += figure(s.pressure) + figure(s.vorticity);
  }
  b += "<h2 id=\"series\">Time series</h2>\n" + grid(f.series);
  b += "<h3>All cases (paper Fig. 5)</h3>\n" + grid(study_fig5);
  b += "<h2 id=\"axis\">Pressure along the axis (paper Fig. 6)</h2>\n" + figure(f.fig6);
  b += "<h2 id=\"energy\">Energy balance</h2>\n" + figure(f.energy);
  if (ix.contains("el_true_split") && ix["el_true_split"].is_object()) {
    b += "<h3>Split of the true energy loss over the control volume V–A</h3>\n<p>indices.json <code>el_true_split</code> "
         "[dyn/cm²]; el_true = " + html_number(c.value("el_true")) + " dyn/cm².</p>\n<div class=\"table-wrap\"><table><tr>";
    for (const auto& [k, v] : ix["el_true_split"].items()) b += "<th>" + esc(k) + "</th>";
    b += "</tr><tr>";
    for (const auto& [k, v] : ix["el_true_split"].items())
      b += "<td class=\"num\">" + html_number(v.is_number() ? v.get<double>() : std::nan("")) + "</td>";
    b += "</tr></table></div>\n";
  }

  b += "<h2 id=\"indices\">Indices</h2>\n<p>indices.json <code>quantities</code>: value (simulation unit), clinical "
       "value, and the value with the index's sections moved by −/+ a quarter leaflet length (sensitivity; n/a when "
       "the index does not depend on a section).</p>\n<div class=\"table-wrap\"><table>\n<tr><th>quantity</th><th>value</th>"
       "<th>unit</th><th>clinical</th><th>clinical unit</th><th>sections −</th><th>sections +</th></tr>\n";
  for (const std::string& key : quantity_keys(study)) {
    const Json* q = ix.contains("quantities") && ix["quantities"].contains(key) ? &ix["quantities"][key] : nullptr;
    const contract::QuantityInfo* info = contract::find_quantity(key);
    b += "<tr><td><code>" + esc(key) + "</code>" + (info ? "<br><small>" + esc(std::string(info->label)) + "</small>" : "") + "</td>";
    if (!q || !q->is_object()) {
      b += "<td class=\"muted\" colspan=\"6\">not in indices.json</td></tr>\n";
      continue;
    }
    b += "<td class=\"num\">" + html_number(num_of(*q, "value")) + "</td><td>" + pretty_unit(text_of(*q, "unit")) +
         "</td><td class=\"num\">" + html_number(num_of(*q, "clinical")) + "</td><td>" +
         pretty_unit(text_of(*q, "clinical_unit")) + "</td><td class=\"num\">" + html_number(num_of(*q, "minus")) +
         "</td><td class=\"num\">" + html_number(num_of(*q, "plus")) + "</td></tr>\n";
  }
  b += "</table></div>\n";
  if (ix.contains("dimensionless") && ix["dimensionless"].is_object() && !ix["dimensionless"].empty()) {
    b += "<h3>Dimensionless forms</h3>\n<div class=\"table-wrap\"><table><tr><th>name</th><th>value</th></tr>\n";
    for (const auto& [k, v] : ix["dimensionless"].items())
      b += "<tr><td><code>" + esc(k) + "</code></td><td class=\"num\">" +
           html_number(v.is_number() ? v.get<double>() : std::nan("")) + "</td></tr>\n";
    b += "</table></div>\n";
  }
  b += "<h3>Severity</h3>\n<div class=\"table-wrap\"><table><tr><th>TPG</th><th>EOA</th></tr><tr>" +
       severity_cell(severity_of(c), "tpg") + severity_cell(severity_of(c), "eoa") + "</tr></table></div>\n";
  b += ladder_section(c, f);
  b += "<h2 id=\"quality\">Quality flags</h2>\n" + quality_rows({&c}, false);
  b += "<p><a href=\"index.html\">Back to the study</a></p>\n";
  return html_page("Case " + c.name, b);
}

}  // namespace reports
