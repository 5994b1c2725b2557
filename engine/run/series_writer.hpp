#pragma once
// series.csv: one row per StepRecord, the columns of contract::series_fields() (docs/results.md
// "series.csv"). Written to series.csv.partial and committed when the run completes; a resumed
// run continues the .partial after its checkpoint's step (the finished file is then
// byte-identical to an uninterrupted run's).
#include <filesystem>
#include <memory>

#include "engine/run/observer.hpp"
#include "contract/csv.hpp"

namespace engine {

class SeriesWriter final : public Observer {
 public:
  explicit SeriesWriter(std::filesystem::path file);
  void on_start(const RunStart& start) override;
  // Throws InvalidInput when a resumed run does not continue at the step after its checkpoint.
  void on_step(const StepView& step) override;
  void on_end(RunEnd end) override;

 private:
  std::filesystem::path file_;
  std::unique_ptr<contract::CsvWriter> csv_;
  long next_step_ = 0;  // the step the next record must have
};

}  // namespace engine
