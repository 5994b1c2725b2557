#include "study/section_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <stdexcept>

#include "indices/samples.hpp"
#include "indices/section_quantities.hpp"

namespace study {

namespace {

indices::SectionProfile full_profile(const engine::SectionSample& s) {
  indices::SectionProfile half{s.y, s.ux, s.p, indices::ChannelExtent::half};
  return indices::to_full_channel(half);
}

}  // namespace

// How far above the least jet area (in tolerances) the dip about it reaches.
constexpr double kDipTolerances = 5.0;

double vena_contracta_x(const SectionPlan& plan, std::span<const double> jet_areas, const SectionsConfig& sections) {
  const std::vector<int> c = candidates_up_to(plan, sections.aorta_x);
  const auto has_jet = [&](std::size_t k) { return jet_areas[c[k]] > 0.0; };
  std::size_t least = c.size();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (has_jet(k) && (least == c.size() || jet_areas[c[k]] < jet_areas[c[least]])) least = k;
  if (least == c.size()) return std::numeric_limits<double>::quiet_NaN();
  const double tolerance = sections.vena_contracta_tolerance;
  if (!(tolerance > 0.0)) return plan.x[c[least]];
  // The dip about the argmin: the neighbouring candidates (with forward flow, none skipped) whose
  // area is within 5 tolerances of the least. Outside it the weights would be below exp(-5)
  // anyway; a separate dip beyond a higher bump is another minimum, not this one's plateau.
  const double a_min = jet_areas[c[least]], ceiling = (1.0 + kDipTolerances * tolerance) * a_min;
  const auto in_dip = [&](std::size_t k) { return has_jet(k) && jet_areas[c[k]] <= ceiling; };
  std::size_t first = least, last = least;
  while (first > 0 && in_dip(first - 1)) --first;
  while (last + 1 < c.size() && in_dip(last + 1)) ++last;
  double weighted = 0.0, total = 0.0;
  for (std::size_t k = first; k <= last; ++k) {
    const double w = std::exp(-(jet_areas[c[k]] - a_min) / (tolerance * a_min));
    weighted += w * plan.x[c[k]];
    total += w;
  }
  return weighted / total;
}

SectionRecorder::SectionRecorder(std::filesystem::path folder, const CaseConfig& config, SectionPlan plan,
                                 long first_step, std::vector<double> axis_times, long cycle_steps)
    : folder_(std::move(folder)), config_(config), plan_(std::move(plan)), first_step_(first_step),
      axis_times_(std::move(axis_times)), cycle_steps_(cycle_steps) {}

void SectionRecorder::on_start(const engine::RunStart& start) {
  probe_ = std::make_unique<engine::FieldProbe>(start.mesh);
  axis_steps_ = engine::snapshot_steps(start.grid, axis_times_);
  // 4 samples per cell across the widest section, and the axis every half of its finest cell.
  double height = 0, cell = INFINITY;
  for (const double x : plan_.x) {
    const engine::SectionExtent e = probe_->section_extent(x);
    height = std::max(height, e.upper - e.lower);
    cell = std::min(cell, e.smallest_cell);
  }
  samples_ = config_.sections.samples > 0 ? config_.sections.samples : static_cast<int>(std::lround(4.0 * height / cell)) + 1;
  axis_spacing_ = 0.5 * start.mesh.smallest_edge(start.mesh.tag("axis"));
  const auto open = [&](const char* name, std::vector<contract::CsvColumn> columns) {
    return std::make_unique<contract::CsvWriter>(
        folder_ / name, std::move(columns), start.resumed ? contract::CsvMode::resume_sparse : contract::CsvMode::create,
        static_cast<double>(start.first_step - 1));
  };
  sections_ = open("sections.csv", contract::columns_of<contract::SectionRecord>());
  axis_ = open("axis.csv", contract::columns_of<contract::AxisRecord>());
}

SectionRecorder::Measure SectionRecorder::measure(const Eigen::VectorXd& state, int section, long n, double t) const {
  const double x = plan_.x[section];
  const engine::SectionIntegrals integrals = probe_->integrate_section(state, x);
  Measure m;
  m.profile = probe_->sample_section(state, x, samples_);
  const indices::SectionQuantities q = indices::section_quantities(full_profile(m.profile));
  contract::SectionRecord& r = m.record;
  r.step = n;
  r.t = t;
  r.x = x;
  r.Q = indices::full_channel_flow_rate(integrals.flow_rate);  // exact, not from samples
  r.p_mean = integrals.mean_pressure;
  r.u_max = q.peak_velocity;
  r.a_jet = q.jet_area;
  // Stokes flow (convection off) carries no kinetic energy flux in its energy balance.
  const double kinetic = config_.fluid.convection ? config_.fluid.rho * integrals.kinetic_energy_flux : 0.0;
  r.energy_flux = 2.0 * (integrals.pressure_work + kinetic - config_.fluid.eta * integrals.strain_work);
  return m;
}

void SectionRecorder::record_axis(const Eigen::VectorXd& state, long n, double t) {
  const double length = config_.geometry.length;
  const int count = static_cast<int>(std::floor(length / axis_spacing_ + 1e-9)) + 1;
  std::vector<engine::Point> points;
  for (int k = 0; k < count; ++k) points.emplace_back(std::min(k * axis_spacing_, length), 0.0);
  const engine::ProbeSamples s = probe_->sample_points(state, points);
  for (int k = 0; k < count; ++k) {
    const double speed2 = s.ux[k] * s.ux[k] + s.uy[k] * s.uy[k];
    const contract::AxisRecord r{n, t, points[k].x(), s.ux[k], s.p[k], s.p[k] + 0.5 * config_.fluid.rho * speed2};
    axis_->append(contract::row_of(r));
  }
}

void SectionRecorder::on_step(const engine::StepView& step) {
  const long n = step.record.step;
  const double t = step.record.t;
  const Eigen::VectorXd& state = step.fluid.state();
  if (std::binary_search(axis_steps_.begin(), axis_steps_.end(), n)) record_axis(state, n, t);
  if (n < first_step_) return;
  if (cycle_steps_ > 0 && n % cycle_steps_ == 1 % cycle_steps_) peak_flow_ = -1e300;  // a new cycle
  std::vector<double> jet_areas(plan_.x.size());
  std::vector<engine::SectionSample> profiles(plan_.x.size());
  double valve_flow = 0;
  for (int i = 0; i < static_cast<int>(plan_.x.size()); ++i) {
    Measure m = measure(state, i, n, t);
    jet_areas[i] = m.record.a_jet;
    if (i == plan_.valve) valve_flow = m.record.Q;
    sections_->append(contract::row_of(m.record));
    profiles[i] = std::move(m.profile);
  }
  if (valve_flow > peak_flow_) {
    peak_flow_ = valve_flow;
    peak_time_ = t;
    peak_jet_areas_ = std::move(jet_areas);
    peak_profiles_ = std::move(profiles);
  }
}

void SectionRecorder::write_profiles() const {
  contract::CsvWriter csv(folder_ / "profiles.csv", contract::columns_of<contract::ProfileRecord>());
  if (!peak_profiles_.empty()) {
    const double vc_x = vena_contracta_x(plan_, peak_jet_areas_, config_.sections);
    const int vc = std::isnan(vc_x) ? -1 : nearest_candidate(plan_, vc_x);
    for (int section : {plan_.ventricle, vc, plan_.aorta}) {
      if (section < 0) continue;
      const engine::SectionSample& s = peak_profiles_[section];
      // Full channel: the mirror image (y < 0) first, then the sampled half.
      const int n = static_cast<int>(s.y.size());
      for (int k = n - 1; k >= 1; --k) {
        csv.append(contract::row_of(contract::ProfileRecord{s.x, peak_time_, -s.y[k], s.ux[k], -s.uy[k], s.p[k]}));
      }
      for (int k = 0; k < n; ++k) {
        csv.append(contract::row_of(contract::ProfileRecord{s.x, peak_time_, s.y[k], s.ux[k], s.uy[k], s.p[k]}));
      }
    }
  }
  csv.commit();
}

void SectionRecorder::on_end(engine::RunEnd end) {
  if (end != engine::RunEnd::completed) return;
  sections_->commit();
  axis_->commit();
  write_profiles();
}

std::vector<double> SectionRecorder::saved_state() const {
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

void SectionRecorder::restore_state(std::span<const double> saved) {
  const auto fail = [] { throw std::runtime_error("section recorder: malformed checkpoint data"); };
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
