#include "study/cycle_watch.hpp"

#include <cmath>

#include "contract/csv.hpp"
#include "study/case_indices.hpp"
#include "study/to_engine.hpp"

namespace study {

CycleWatch::CycleWatch(std::filesystem::path folder, const CaseConfig& config, SectionPlan plan)
    : folder_(std::move(folder)), config_(config), plan_(std::move(plan)) {}

void CycleWatch::on_start(const engine::RunStart& start) {
  period_steps_ = std::lround(inlet_period(config_) / start.grid.dt);
}

void CycleWatch::on_step(const engine::StepView& step) {
  const long n = step.record.step;
  if (config_.time.periodicity <= 0 || period_steps_ <= 0 || n % period_steps_ != 0) return;
  const long cycle = n / period_steps_;
  if (cycle < config_.time.min_cycles) return;
  // The two cycles' indices from the rows written so far (flushed at every record).
  const contract::CsvTable sections = contract::read_csv(folder_ / "sections.csv.partial");
  const contract::CsvTable series = contract::read_csv(folder_ / "series.csv.partial");
  const double period = inlet_period(config_);
  try {
    const auto last = compute_indices(config_, plan_, sections, series, step.record.t);
    const auto previous = compute_indices(config_, plan_, sections, series, step.record.t - period);
    last_change_ = cycle_change(previous, last);
  } catch (const std::exception&) {  // a cycle without ejection (no index): not periodic yet
    last_change_.reset();
  }
  finished_ = last_change_ && *last_change_ <= config_.time.periodicity;
}

std::vector<double> CycleWatch::saved_state() const {
  return last_change_ ? std::vector<double>{*last_change_} : std::vector<double>{};
}

void CycleWatch::restore_state(std::span<const double> state) {
  if (!state.empty()) last_change_ = state[0];
}

}  // namespace study
