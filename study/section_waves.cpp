#include "study/section_waves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "contract/records.hpp"
#include "engine/common/errors.hpp"

namespace study {

using indices::Waveform;

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::vector<SectionWaves> split_sections(const SectionPlan& plan, const contract::CsvTable& table, double begin, double end) {
  std::vector<SectionWaves> waves(plan.x.size());
  using contract::SectionRecord;
  const auto& t = contract::column(table, &SectionRecord::t);
  const auto& x = contract::column(table, &SectionRecord::x);
  const auto& q = contract::column(table, &SectionRecord::Q);
  const auto& p = contract::column(table, &SectionRecord::p_mean);
  const auto& u = contract::column(table, &SectionRecord::u_max);
  const auto& a = contract::column(table, &SectionRecord::a_jet);
  const auto& f = contract::column(table, &SectionRecord::energy_flux);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (t[r] < begin - 1e-9 || t[r] > end + 1e-9) continue;
    const int s = find_section(plan, x[r]);
    if (s < 0) throw std::runtime_error(table.file.string() + ": section x = " + engine::to_text(x[r]) + " is not in the plan");
    SectionWaves& w = waves[s];
    for (auto [wave, value] : {std::pair{&w.flow_rate, q[r]}, {&w.mean_pressure, p[r]}, {&w.peak_velocity, u[r]},
                               {&w.jet_area, a[r]}, {&w.energy_flux, f[r]}}) {
      wave->t.push_back(t[r]);
      wave->values.push_back(value);
    }
  }
  for (std::size_t s = 0; s < waves.size(); ++s) {
    if (waves[s].flow_rate.t.size() < 2)
      throw std::runtime_error(table.file.string() + ": fewer than two samples at x = " + engine::to_text(plan.x[s]));
    // Every section holds the same steps (the vena-contracta waveforms combine them step by step).
    if (waves[s].flow_rate.t != waves.front().flow_rate.t)
      throw std::runtime_error(table.file.string() + ": the section at x = " + engine::to_text(plan.x[s]) + " has " +
                               std::to_string(waves[s].flow_rate.t.size()) + " samples in the cycle, the one at x = " +
                               engine::to_text(plan.x.front()) + " " + std::to_string(waves.front().flow_rate.t.size()) +
                               " (or at other times): sections.csv is incomplete");
  }
  return waves;
}

SectionWaves waves_at(const SectionPlan& plan, const std::vector<SectionWaves>& w, double x) {
  const std::vector<int>& c = plan.candidates;
  if (c.empty()) throw std::logic_error("waves_at: the plan has no vena-contracta candidate");
  if (c.size() == 1) return w[c[0]];
  std::size_t k = 0;
  while (k + 2 < c.size() && plan.x[c[k + 1]] <= x) ++k;
  const double theta = std::clamp((x - plan.x[c[k]]) / (plan.x[c[k + 1]] - plan.x[c[k]]), 0.0, 1.0);
  if (theta < 1e-6) return w[c[k]];
  if (theta > 1.0 - 1e-6) return w[c[k + 1]];
  SectionWaves result = w[c[k]];
  const SectionWaves& next = w[c[k + 1]];
  const auto blend = [theta](Waveform& a, const Waveform& b) {
    for (std::size_t i = 0; i < a.values.size(); ++i) a.values[i] = (1.0 - theta) * a.values[i] + theta * b.values[i];
  };
  blend(result.flow_rate, next.flow_rate);
  blend(result.mean_pressure, next.mean_pressure);
  blend(result.peak_velocity, next.peak_velocity);
  blend(result.jet_area, next.jet_area);
  blend(result.energy_flux, next.energy_flux);
  return result;
}

SectionWaves envelope_of(const SectionPlan& plan, const std::vector<SectionWaves>& w, double aorta_x) {
  SectionWaves e = w[plan.candidates.front()];
  for (Waveform* wave : {&e.flow_rate, &e.energy_flux}) std::fill(wave->values.begin(), wave->values.end(), nan);
  const std::vector<int> up_to_aorta = candidates_up_to(plan, aorta_x);
  for (std::size_t k = 0; k < e.peak_velocity.t.size(); ++k) {
    double u = -std::numeric_limits<double>::infinity(), p = std::numeric_limits<double>::infinity(), a = p;
    bool undefined = false;  // a NaN sample makes the step's extremum NaN, as a section's would be
    for (int c : up_to_aorta) {
      const double uc = w[c].peak_velocity.values[k], pc = w[c].mean_pressure.values[k], ac = w[c].jet_area.values[k];
      undefined = undefined || std::isnan(uc) || std::isnan(pc) || std::isnan(ac);
      u = std::max(u, uc);
      p = std::min(p, pc);
      if (ac > 0.0) a = std::min(a, ac);
    }
    e.peak_velocity.values[k] = undefined ? nan : u;
    e.mean_pressure.values[k] = undefined ? nan : p;
    e.jet_area.values[k] = undefined ? nan : std::isfinite(a) ? a : 0.0;
  }
  return e;
}

}  // namespace study
