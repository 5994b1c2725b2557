#include "engine/run/run.hpp"

#include <algorithm>
#include <memory>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/coupling/fixed_point.hpp"
#include "engine/run/case_model.hpp"
#include "engine/run/series_writer.hpp"
#include "engine/run/snapshot_writer.hpp"

namespace engine {

namespace {

// Every observer's saved_state, as one block of the checkpoint: the count, then per observer its
// size and values.
std::vector<double> encode_states(const std::vector<Observer*>& observers) {
  std::vector<double> out{static_cast<double>(observers.size())};
  for (const Observer* o : observers) {
    const std::vector<double> state = o->saved_state();
    out.push_back(static_cast<double>(state.size()));
    out.insert(out.end(), state.begin(), state.end());
  }
  return out;
}

void restore_states(const std::filesystem::path& file, std::span<const double> data,
                    const std::vector<Observer*>& observers) {
  const auto fail = [&file](const std::string& why) {
    throw CheckpointError("checkpoint " + file.string() + ": " + why);
  };
  if (data.empty() || data[0] != static_cast<double>(observers.size()))
    fail("holds the state of " + (data.empty() ? std::string("no") : to_text(data[0])) + " observers, this run has " +
         std::to_string(observers.size()) + " (another study version or observer list)");
  std::size_t at = 1;
  for (Observer* o : observers) {
    if (at >= data.size()) fail("the observer states end early");
    const double size = data[at++];
    if (!(size >= 0 && size <= static_cast<double>(data.size() - at))) fail("inconsistent observer state sizes");
    o->restore_state(data.subspan(at, static_cast<std::size_t>(size)));
    at += static_cast<std::size_t>(size);
  }
  if (at != data.size()) fail("trailing observer state values");
}

// Writes the checkpoint every `every` steps with the states of the observers before it, then
// drops the factorisations so that the run going on and a run restarted from the file factorise
// at the same steps.
class CheckpointWriter final : public Observer {
 public:
  CheckpointWriter(CaseModel& model, std::filesystem::path file, long every, std::vector<Observer*> observers)
      : model_(model), file_(std::move(file)), every_(every), observers_(std::move(observers)) {}
  void on_step(const StepView& step) override {
    if (step.record.step % every_ != 0) return;
    model_.write_checkpoint(file_, step.record.step, encode_states(observers_));
    model_.request_refactorisation();
    ++written_;
  }
  long written() const { return written_; }

 private:
  CaseModel& model_;
  std::filesystem::path file_;
  long every_;
  std::vector<Observer*> observers_;
  long written_ = 0;
};

void notify(const std::vector<Observer*>& observers, const StepRecord& record, CaseModel& model) {
  const std::optional<SurfaceView> surface = model.surface();
  const StepView view{record, model.fluid(), surface ? &*surface : nullptr};
  for (Observer* o : observers) o->on_step(view);
}

}  // namespace

void validate(const CaseInput& input) {
  if (input.time.mode == TimeMode::transient) validate(input.time.grid);
  require(input.output.checkpoint_every >= 0, "output.checkpoint_every",
          static_cast<double>(input.output.checkpoint_every), "must be at least 0");
  if (input.structure) {
    validate(*input.structure);
    validate(input.coupling.coupling);
    if (input.coupling.coupling.acceleration == CouplingParams::Acceleration::aitken)
      validate(input.coupling.coupling.aitken);
    else
      require(input.coupling.coupling.constant_relaxation > 0.0 && input.coupling.coupling.constant_relaxation <= 1.0,
              "coupling.constant_relaxation", input.coupling.coupling.constant_relaxation, "must lie in (0, 1]");
    require(input.coupling.spacing_factor > 0.0, "surface.spacing_factor", input.coupling.spacing_factor,
            "must be positive");
    if (input.time.mode == TimeMode::steady && input.structure->mode != MotionMode::fixed)
      throw InvalidInput("valve.mode", input.structure->mode == MotionMode::free ? "free" : "prescribed",
                         "a steady solve needs a leaflet at rest (fixed)");
  }
  if (input.time.mode == TimeMode::steady && input.fluid.convection && input.structure)
    throw InvalidInput("fluid.convection", "true", "the steady solve past a valve is Stokes flow: turn convection off");
}

RunSummary run(const CaseInput& input, const std::vector<Observer*>& caller,
               const std::optional<std::filesystem::path>& resume_from) {
  validate(input);
  const bool steady = input.time.mode == TimeMode::steady;
  if (steady && resume_from) throw InvalidInput("resume", resume_from->string(), "a steady run has no checkpoints");
  CaseModel model(input);

  std::vector<std::unique_ptr<Observer>> own;
  const std::filesystem::path& folder = input.output.folder;
  if (!folder.empty()) {
    own.push_back(std::make_unique<SeriesWriter>(folder / "series.csv"));
    own.push_back(std::make_unique<SnapshotWriter>(folder, input.output.snapshot_times));
  }
  std::vector<Observer*> observers;
  for (const auto& o : own) observers.push_back(o.get());
  observers.insert(observers.end(), caller.begin(), caller.end());
  std::unique_ptr<CheckpointWriter> checkpoints;
  if (!folder.empty() && !steady && input.output.checkpoint_every > 0) {
    checkpoints = std::make_unique<CheckpointWriter>(model, folder / "checkpoint.bin", input.output.checkpoint_every,
                                                     observers);
    observers.push_back(checkpoints.get());
  }

  const TimeGrid grid = steady ? TimeGrid{0.0, 1.0, 1} : input.time.grid;
  RunSummary summary;
  summary.first_step = steady ? 0 : 1;
  bool resumed = false;
  if (resume_from) {
    const CheckpointContent content = model.read_checkpoint(*resume_from);
    if (content.step > grid.steps)
      throw CheckpointError("checkpoint " + resume_from->string() + ": written after step " +
                            std::to_string(content.step) + ", beyond this run's " + std::to_string(grid.steps) +
                            " steps");
    if (model.fluid().time() != grid.time(content.step))
      throw InvalidInput("solver time at restart", to_text(model.fluid().time()),
                         "expected grid.time(" + std::to_string(content.step) + ") = " +
                             to_text(grid.time(content.step)) + " (restored from another grid?)");
    std::vector<Observer*> stateful(observers.begin(), observers.end() - (checkpoints ? 1 : 0));
    restore_states(*resume_from, content.extra, stateful);
    summary.first_step = content.step + 1;
    resumed = true;
  }

  try {
    const std::optional<SurfaceView> surface = model.surface();
    const RunStart start{model.mesh(), grid, summary.first_step, resumed, model.fluid(), surface ? &*surface : nullptr};
    for (Observer* o : observers) o->on_start(start);
    if (steady) {
      model.solve_steady();
      for (long n = 0; n <= 1; ++n) notify(observers, model.record(n, grid.time(n)), model);
      summary.last_step = 1;
    } else {
      for (long n = summary.first_step; n <= grid.steps; ++n) {
        model.step(grid.time(n), grid.dt);
        notify(observers, model.record(n, grid.time(n)), model);
        summary.last_step = n;
        if (std::any_of(observers.begin(), observers.end(), [](const Observer* o) { return o->finished(); })) break;
      }
    }
  } catch (...) {
    for (Observer* o : observers) o->on_end(RunEnd::aborted);
    throw;
  }
  for (Observer* o : observers) o->on_end(RunEnd::completed);
  summary.checkpoints = checkpoints ? checkpoints->written() : 0;
  summary.linear_solver = model.fluid_counts();
  return summary;
}

}  // namespace engine
