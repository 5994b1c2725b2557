#pragma once
// Cycles until periodic (time.periodicity > 0): an observer that, at the end of every cycle from
// time.min_cycles on, computes the indices of the last four cycles (those recorded: from cycle
// min_cycles - 1 on) from the case's files as written so far (series.csv.partial,
// sections.csv.partial: the section recorder must come before it among the observers) and ends
// the run when the response is periodic within the tolerance, with a period of one cycle or of
// two (cycle_period.hpp). time.cycles stays the most.
#include <filesystem>
#include <span>
#include <vector>

#include "engine/run/observer.hpp"
#include "study/case_config.hpp"
#include "study/cycle_period.hpp"
#include "study/section_plan.hpp"

namespace study {

class CycleWatch final : public engine::Observer {
 public:
  CycleWatch(std::filesystem::path folder, const CaseConfig& config, SectionPlan plan);
  void on_start(const engine::RunStart& start) override;
  void on_step(const engine::StepView& step) override;
  bool finished() const override { return finished_; }
  // The assessment of the last check.
  const CyclePeriod& last_period() const { return period_; }
  std::vector<double> saved_state() const override;
  void restore_state(std::span<const double> state) override;

 private:
  std::filesystem::path folder_;
  CaseConfig config_;
  SectionPlan plan_;
  long period_steps_ = 0;
  bool finished_ = false;
  CyclePeriod period_;
};

}  // namespace study
