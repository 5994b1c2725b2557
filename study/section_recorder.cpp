#include "study/section_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/common/errors.hpp"
#include "indices/samples.hpp"
#include "indices/section_quantities.hpp"

namespace study {

namespace {

std::unique_ptr<engine::CsvWriter> open_csv(const std::filesystem::path& file, std::vector<engine::CsvColumn> columns,
                                            long resume_step) {
  return std::make_unique<engine::CsvWriter>(file, std::move(columns),
                                             resume_step > 0 ? engine::CsvMode::resume_sparse : engine::CsvMode::create,
                                             static_cast<double>(resume_step));
}

indices::SectionProfile full_profile(const engine::SectionSample& s) {
  indices::SectionProfile half{s.y, s.ux, s.p, indices::ChannelExtent::half};
  return indices::to_full_channel(half);
}

}  // namespace

int vena_contracta(const SectionPlan& plan, std::span<const double> jet_areas, double aorta_x) {
  int best = -1;
  for (int c : plan.candidates) {
    if (plan.x[c] > aorta_x + 1e-12 || !(jet_areas[c] > 0.0)) continue;
    if (best < 0 || jet_areas[c] < jet_areas[best]) best = c;
  }
  return best;
}

SectionRecorder::SectionRecorder(const std::filesystem::path& folder, const engine::Mesh& mesh,
                                 const CaseConfig& config, SectionPlan plan, long first_step,
                                 std::vector<long> axis_steps, long resume_step)
    : folder_(folder), mesh_(mesh), config_(config), plan_(std::move(plan)), first_step_(first_step),
      axis_steps_(std::move(axis_steps)), probe_(mesh) {
  const std::string power = "erg/(s cm)";
  sections_ = open_csv(folder_ / "sections.csv",
                       {{"step", "1"}, {"t", "s"}, {"x", "cm"}, {"Q", "cm^2/s"}, {"p_mean", "dyn/cm^2"},
                        {"u_max", "cm/s"}, {"a_jet", "cm"}, {"energy_flux", power}},
                       resume_step);
  axis_ = open_csv(folder_ / "axis.csv",
                   {{"step", "1"}, {"t", "s"}, {"x", "cm"}, {"ux", "cm/s"}, {"p", "dyn/cm^2"}, {"p_total", "dyn/cm^2"}},
                   resume_step);
  current_profiles_.resize(plan_.x.size());
}

SectionMeasure SectionRecorder::measure(const Eigen::VectorXd& state, int section, bool keep_profile) {
  const double x = plan_.x[section];
  const engine::SectionIntegrals integrals = probe_.integrate_section(state, x);
  engine::SectionSample sample = probe_.sample_section(state, x, plan_.samples);
  const indices::SectionQuantities q = indices::section_quantities(full_profile(sample));
  SectionMeasure m;
  m.flow_rate = indices::full_channel_flow_rate(integrals.flow_rate);  // exact, not from samples
  m.mean_pressure = integrals.mean_pressure;
  m.peak_velocity = q.peak_velocity;
  m.jet_area = q.jet_area;
  // Stokes flow (convection off) carries no kinetic energy flux in its energy balance.
  const double kinetic = config_.fluid.convection ? config_.fluid.rho * integrals.kinetic_energy_flux : 0.0;
  m.energy_flux = 2.0 * (integrals.pressure_work + kinetic - config_.fluid.eta * integrals.strain_work);
  if (keep_profile) current_profiles_[section] = std::move(sample);
  return m;
}

void SectionRecorder::record(const engine::FluidSolver& fluid, long n, std::optional<double> time) {
  const double t = time.value_or(fluid.time());
  const Eigen::VectorXd& state = fluid.state();
  if (std::binary_search(axis_steps_.begin(), axis_steps_.end(), n)) {
    const double spacing = 0.5 * config_.mesh.h;
    const int count = static_cast<int>(std::floor(config_.geometry.length / spacing + 1e-9)) + 1;
    std::vector<engine::Point> points;
    for (int k = 0; k < count; ++k) points.emplace_back(std::min(k * spacing, config_.geometry.length), 0.0);
    const engine::ProbeSamples s = probe_.sample_points(state, points);
    for (int k = 0; k < count; ++k) {
      const double speed2 = s.ux[k] * s.ux[k] + s.uy[k] * s.uy[k];
      const double row[] = {static_cast<double>(n), t, points[k].x(), s.ux[k], s.p[k],
                            s.p[k] + 0.5 * config_.fluid.rho * speed2};
      axis_->append(row);
    }
  }
  if (n < first_step_) return;
  std::vector<double> jet_areas(plan_.x.size());
  double valve_flow = 0;
  for (int i = 0; i < static_cast<int>(plan_.x.size()); ++i) {
    const SectionMeasure m = measure(state, i, true);
    jet_areas[i] = m.jet_area;
    if (i == plan_.valve) valve_flow = m.flow_rate;
    const double row[] = {static_cast<double>(n), t, plan_.x[i], m.flow_rate, m.mean_pressure,
                          m.peak_velocity, m.jet_area, m.energy_flux};
    sections_->append(row);
  }
  if (valve_flow > peak_flow_) {
    peak_flow_ = valve_flow;
    peak_time_ = t;
    peak_jet_areas_ = std::move(jet_areas);
    peak_profiles_ = current_profiles_;
  }
}

void SectionRecorder::write_profiles() const {
  engine::CsvWriter csv(folder_ / "profiles.csv", {{"x", "cm"}, {"t", "s"}, {"y", "cm"}, {"ux", "cm/s"},
                                                   {"uy", "cm/s"}, {"p", "dyn/cm^2"}});
  if (!peak_profiles_.empty()) {
    const int vc = vena_contracta(plan_, peak_jet_areas_, config_.sections.aorta_x);
    for (int section : {plan_.ventricle, vc, plan_.aorta}) {
      if (section < 0) continue;
      const engine::SectionSample& s = peak_profiles_[section];
      // Full channel: the mirror image (y < 0) first, then the sampled half.
      const int n = static_cast<int>(s.y.size());
      for (int k = n - 1; k >= 1; --k) {
        const double row[] = {s.x, peak_time_, -s.y[k], s.ux[k], -s.uy[k], s.p[k]};
        csv.append(row);
      }
      for (int k = 0; k < n; ++k) {
        const double row[] = {s.x, peak_time_, s.y[k], s.ux[k], s.uy[k], s.p[k]};
        csv.append(row);
      }
    }
  }
  csv.commit();
}

void SectionRecorder::finish(bool completed) {
  if (!completed) return;
  sections_->commit();
  axis_->commit();
  write_profiles();
}

std::vector<double> SectionRecorder::save() const {
  std::vector<double> out{peak_flow_, peak_time_, static_cast<double>(peak_profiles_.size())};
  if (peak_profiles_.empty()) return out;
  out.insert(out.end(), peak_jet_areas_.begin(), peak_jet_areas_.end());
  for (const engine::SectionSample& s : peak_profiles_) {
    out.push_back(s.x);
    out.push_back(s.lower);
    out.push_back(s.upper);
    out.push_back(static_cast<double>(s.y.size()));
    for (const auto* v : {&s.y, &s.ux, &s.uy, &s.p}) out.insert(out.end(), v->begin(), v->end());
  }
  return out;
}

void SectionRecorder::restore(std::span<const double> saved) {
  const auto fail = [] { throw engine::Error("section recorder: malformed checkpoint data"); };
  if (saved.size() < 3) fail();
  peak_flow_ = saved[0];
  peak_time_ = saved[1];
  const std::size_t sections = static_cast<std::size_t>(saved[2]);
  peak_profiles_.clear();
  peak_jet_areas_.clear();
  if (sections == 0) return;
  if (sections != plan_.x.size()) fail();
  std::size_t at = 3;
  const auto take = [&](std::size_t count) {
    if (at + count > saved.size()) fail();
    std::vector<double> v(saved.begin() + at, saved.begin() + at + count);
    at += count;
    return v;
  };
  peak_jet_areas_ = take(sections);
  for (std::size_t i = 0; i < sections; ++i) {
    engine::SectionSample s;
    const std::vector<double> head = take(4);
    s.x = head[0];
    s.lower = head[1];
    s.upper = head[2];
    const std::size_t n = static_cast<std::size_t>(head[3]);
    s.y = take(n);
    s.ux = take(n);
    s.uy = take(n);
    s.p = take(n);
    s.inside.assign(n, 1);
    peak_profiles_.push_back(std::move(s));
  }
  if (at != saved.size()) fail();
}

}  // namespace study
