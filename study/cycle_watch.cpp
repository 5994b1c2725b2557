#include "study/cycle_watch.hpp"

#include <algorithm>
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
  // The recorded cycles' indices from the rows written so far (flushed at every record).
  const contract::CsvTable sections = contract::read_csv(folder_ / "sections.csv.partial");
  const contract::CsvTable series = contract::read_csv(folder_ / "series.csv.partial");
  const int recorded = static_cast<int>(std::min<long>(4, cycle - config_.time.min_cycles + 2));
  const auto cycles = last_cycles_indices(config_, plan_, sections, series, step.record.t, recorded);
  period_ = assess_period(cycles, config_.time.periodicity);
  finished_ = period_.cycles > 0;
}

std::vector<double> CycleWatch::saved_state() const {
  return {period_.change_one_apart, period_.change_two_apart, static_cast<double>(period_.cycles)};
}

void CycleWatch::restore_state(std::span<const double> state) {
  if (state.size() != 3) return;  // a checkpoint before the first check
  period_ = {state[0], state[1], static_cast<int>(state[2])};
}

}  // namespace study
