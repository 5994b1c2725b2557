#include "engine/run/series_writer.hpp"

#include <string>

#include "engine/common/errors.hpp"

namespace engine {

SeriesWriter::SeriesWriter(std::filesystem::path file) : file_(std::move(file)) {}

void SeriesWriter::on_start(const RunStart& start) {
  const auto columns = contract::columns_of<StepRecord>();
  csv_ = start.resumed ? std::make_unique<contract::CsvWriter>(file_, columns, contract::CsvMode::resume,
                                                             static_cast<double>(start.first_step - 1))
                       : std::make_unique<contract::CsvWriter>(file_, columns);
  next_step_ = start.first_step;
}

void SeriesWriter::on_step(const StepView& step) {
  if (step.record.step != next_step_)
    throw InvalidInput("step of the series record", std::to_string(step.record.step),
                       "expected " + std::to_string(next_step_) + " (steps follow each other, a resumed run "
                       "continues after its checkpoint)");
  csv_->append(contract::row_of(step.record));
  ++next_step_;
}

void SeriesWriter::on_end(RunEnd end) {
  if (end == RunEnd::completed && csv_) csv_->commit();
}

}  // namespace engine
