#include "study/case_runner.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include <stdexcept>
#include <tuple>
#include <vector>

#include "engine/common/errors.hpp"
#include "engine/run/run.hpp"
#include "contract/case_status.hpp"
#include "contract/csv.hpp"
#include "study/case_indices.hpp"
#include "study/config_rules.hpp"
#include "study/cycle_period.hpp"
#include "study/cycle_watch.hpp"
#include "study/code_version.hpp"
#include "study/config_hash.hpp"
#include "study/json_io.hpp"
#include "study/reference_file.hpp"
#include "study/section_plan.hpp"
#include "study/section_recorder.hpp"
#include "study/to_engine.hpp"

namespace study {

namespace fs = std::filesystem;
using nlohmann::json;
using contract::CaseStatus;

namespace {

using Clock = std::chrono::steady_clock;

// The files a complete case holds (besides the snapshots listed in fields.pvd).
const char* const kCaseFiles[] = {"case.json", "status.json", "sections.csv", "axis.csv", "profiles.csv",
                                  "series.csv", "indices.json", "fields.pvd"};

// What the steps of one process cost: wall time by phase and the linear solvers' work.
struct StepTotals {
  contract::PhaseSeconds seconds;
  contract::SolverWork work;
};

json status_json(const CaseJob& job, CaseStatus status, const std::string& reason, double runtime, long steps,
                 const StepTotals* totals = nullptr) {
  json j{{"schema_version", 1}, {"status", name(status)}, {"reason", reason}, {"runtime_s", runtime},
         {"steps", steps},      {"config_hash", case_hash(job.spec.resolved)}, {"code_version", code_version()}};
  // Where the time went, over the steps this process ran (a resumed case: since its restart).
  if (totals) {
    const contract::PhaseSeconds& p = totals->seconds;
    j["phase_s"] = {{"assembly", p.assembly}, {"factorisation", p.factorisation}, {"solve", p.solve},
                    {"placement", p.placement}, {"steps", p.coupling}};
    const contract::SolverWork& w = totals->work;
    j["solver"] = {{"factorisations", w.factorisations},       {"direct_solves", w.direct_solves},
                   {"krylov_solves", w.krylov_solves},
                   {"krylov_iterations", w.krylov_iterations}, {"krylov_fallbacks", w.krylov_fallbacks},
                   {"column_solves", w.column_solves}, {"monolithic_prepares", w.monolithic_prepares}};
  }
  return j;
}

std::optional<json> read_status(const fs::path& folder) {
  try {
    if (fs::exists(folder / "status.json")) return read_json_file(folder / "status.json");
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// Removes what an earlier, different computation left in a case folder (never anything else:
// only a folder that holds a case.json or status.json, or is empty, is a case folder).
void clear_case_folder(const fs::path& folder) {
  if (!fs::exists(folder)) return;
  const bool is_case = fs::exists(folder / "case.json") || fs::exists(folder / "status.json") || fs::is_empty(folder);
  if (!is_case) throw std::runtime_error(folder.string() + ": exists and is not a case folder; refusing to overwrite it");
  for (const auto& entry : fs::directory_iterator(folder)) fs::remove_all(entry.path());
}

// Progress lines and the wall-time limit, checked after every step; the runtime summed over
// restarts is its state across a checkpoint.
class Watch final : public engine::Observer {
 public:
  Watch(double limit, const ProgressSink& sink) : limit_(limit), sink_(sink) {}
  void on_start(const engine::RunStart& start) override {
    grid_ = start.grid;
    first_step_ = start.first_step;
    start_ = Clock::now();
  }
  void on_step(const engine::StepView& step) override {
    totals_.seconds += step.record.seconds;
    totals_.work += step.record.work;
    const long n = step.record.step;
    const double time = step.record.t;
    const double elapsed = seconds();
    if (previous_ + elapsed > limit_)
      throw std::runtime_error("wall-time limit limits.wall_time_s = " + engine::to_text(limit_) +
                               " s exceeded at t = " + engine::to_text(time) + " s (step " + std::to_string(n) +
                               " of " + std::to_string(grid_.steps) + ")");
    if (sink_ && (elapsed >= next_ || n == grid_.steps)) {
      next_ = elapsed + 1.0;
      sink_({time, grid_.time(grid_.steps), n, grid_.steps, (n - first_step_ + 1) / std::max(elapsed, 1e-9)});
    }
  }
  std::vector<double> saved_state() const override { return {runtime()}; }
  void restore_state(std::span<const double> state) override {
    if (state.size() != 1) throw std::runtime_error("checkpoint: no runtime in the study's state");
    previous_ = state[0];
  }
  double runtime() const { return previous_ + seconds(); }
  const StepTotals& totals() const { return totals_; }

 private:
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double limit_;
  ProgressSink sink_;
  engine::TimeGrid grid_;
  long first_step_ = 1;
  double previous_ = 0.0;
  Clock::time_point start_ = Clock::now();
  double next_ = 0.0;
  StepTotals totals_;  // summed over the steps of this process
};

// The steps of the cycles the indices average: from t_end - average_cycles T (inclusive) to the
// end (steady: both records); with a periodicity stop, of every cycle that can be compared or
// averaged: from cycle min_cycles - max(2, average_cycles) + 1 on.
long first_recorded_step(const CaseConfig& config) {
  if (config.time.mode == TimeMode::steady) return 0;
  const long steps = std::lround(config.time.t_end / config.time.dt);
  const long period_steps = std::lround(inlet_period(config) / config.time.dt);
  const long averaged = config.time.average_cycles;
  if (config.time.periodicity > 0) return std::max(1L, (config.time.min_cycles - std::max(2L, averaged)) * period_steps);
  return std::max(1L, steps - averaged * period_steps);
}

// Runs the case's computation into its folder; returns the steps done.
long compute(const CaseJob& job, const ProgressSink& progress, bool resume, double& runtime,
             StepTotals& totals) {
  const CaseConfig& config = job.spec.config;
  const engine::CaseInput input = to_case_input(config, job.folder);
  const long cycle_steps = config.time.periodicity > 0 ? std::lround(inlet_period(config) / config.time.dt) : 0;
  SectionRecorder sections(job.folder, config, plan_sections(config), first_recorded_step(config),
                           config.output.snapshot_times, cycle_steps);
  CycleWatch cycles(job.folder, config, plan_sections(config));
  Watch watch(config.limits.wall_time_s, progress);
  std::optional<fs::path> checkpoint;
  if (resume) checkpoint = job.folder / "checkpoint.bin";
  try {
    const engine::RunSummary summary = engine::run(input, {&sections, &cycles, &watch}, checkpoint);
    runtime = watch.runtime();
    totals = watch.totals();
    return summary.last_step;
  } catch (const engine::InvalidInput& e) {
    runtime = watch.runtime();
    throw std::runtime_error(protocol_message(e));
  } catch (...) {
    runtime = watch.runtime();
    throw;
  }
}

}  // namespace

std::string code_version() { return AVS_CODE_VERSION; }

json computed_config(const json& resolved) {
  json config = resolved;
  if (config.is_object()) config.erase("uncertainty");
  return config;
}

std::string case_hash(const json& resolved) { return config_hash(computed_config(resolved).dump(), code_version()); }

bool case_is_complete(const CaseJob& job) {
  const auto status = read_status(job.folder);
  if (!status || contract::parse_case_status(status->value("status", "")) != CaseStatus::complete) return false;
  if (status->value("config_hash", "") != case_hash(job.spec.resolved) || status->value("code_version", "") != code_version())
    return false;
  for (const char* file : kCaseFiles)
    if (!fs::exists(job.folder / file)) return false;
  return true;
}

std::optional<fs::path> set_aside_superseded(const CaseJob& job) {
  const auto status = read_status(job.folder);
  if (!status || contract::parse_case_status(status->value("status", "")) != CaseStatus::complete) return std::nullopt;
  if (case_is_complete(job)) return std::nullopt;
  std::string version = status->value("code_version", "unknown");
  for (char& ch : version)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '+' || ch == '_')) ch = '_';
  const fs::path shelf = job.folder.parent_path() / kSupersededFolder;
  fs::create_directories(shelf);
  fs::path target = shelf / (job.folder.filename().string() + "@" + version);
  for (int n = 2; fs::exists(target); ++n)
    target = shelf / (job.folder.filename().string() + "@" + version + "." + std::to_string(n));
  fs::rename(job.folder, target);  // same file system: a rename, nothing is copied
  return target;
}

std::vector<std::size_t> cases_to_run(const std::vector<CaseJob>& jobs,
                                      const std::function<void(const std::string&)>& say) {
  std::vector<std::size_t> run;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (case_is_complete(jobs[j])) {
      say("  " + jobs[j].spec.name + ": complete, same configuration and code: skipped");
      continue;
    }
    if (const auto moved = set_aside_superseded(jobs[j]))
      say("  " + jobs[j].spec.name + ": its complete result of another configuration or code moved to " +
          moved->string());
    run.push_back(j);
  }
  std::stable_sort(run.begin(), run.end(), [&](std::size_t a, std::size_t b) {
    return expected_work(jobs[a].spec.config) > expected_work(jobs[b].spec.config);
  });
  return run;
}

double expected_work(const CaseConfig& config) {
  const double steps = config.time.mode == TimeMode::steady ? 1.0 : config.time.t_end / config.time.dt;
  return std::pow(detail::estimated_triangles(config), 1.25) * steps;
}

CaseOutcome run_case(const CaseJob& job, const ProgressSink& progress) {
  CaseOutcome outcome;
  if (case_is_complete(job)) {
    const json status = read_json_file(job.folder / "status.json");
    outcome.complete = outcome.skipped = true;
    outcome.runtime_s = status.value("runtime_s", 0.0);
    outcome.steps = status.value("steps", 0L);
    return outcome;
  }
  const auto status = read_status(job.folder);
  const bool resumable = status && contract::parse_case_status(status->value("status", "")) == CaseStatus::running &&
                         status->value("config_hash", "") == case_hash(job.spec.resolved) &&
                         status->value("code_version", "") == code_version() &&
                         fs::exists(job.folder / "checkpoint.bin") && job.spec.config.time.mode == TimeMode::transient;
  double runtime = 0;
  StepTotals totals;
  try {
    if (!resumable) {
      clear_case_folder(job.folder);
      fs::create_directories(job.folder);
      json case_json{{"schema_version", 1},          {"name", job.spec.name},
                     {"grade", job.spec.grade ? json(*job.spec.grade) : json(nullptr)},
                     {"code_version", code_version()}, {"config_hash", case_hash(job.spec.resolved)},
                     {"config", job.spec.resolved}};
      write_json_atomically(job.folder / "case.json", case_json);
    }
    write_json_atomically(job.folder / "status.json", status_json(job, CaseStatus::running, "", 0.0, 0));
    outcome.resumed = resumable;
    if (job.spec.config.valve.mode == ValveMode::none)
      throw std::runtime_error("valve.mode = \"none\": the study runner computes the indices of valve cases only");
    outcome.steps = compute(job, progress, resumable, runtime, totals);
    const contract::CsvTable sections = contract::read_csv(job.folder / "sections.csv");
    const contract::CsvTable series = contract::read_csv(job.folder / "series.csv");
    const CaseConfig& config = job.spec.config;
    const double t_end = contract::column(series, &contract::StepRecord::t).back();
    const SectionPlan plan = plan_sections(config);
    // The last cycle (its error, when it has no ejection, fails the case), then the ones before
    // it that the periodicity assessment and the average read, oldest first.
    const json last = compute_indices(config, plan, sections, series, t_end);
    const int average = config.time.average_cycles;
    std::vector<json> cycles = last_cycles_indices(config, plan, sections, series, t_end - inlet_period(config),
                                                   std::max(average, config.time.periodicity > 0 ? 4 : 1) - 1);
    cycles.push_back(last);
    // The same assessment as the stop's (CycleWatch); a period of two cycles takes their mean.
    std::optional<CyclePeriod> period;
    if (config.time.periodicity > 0) period = assess_period(cycles, config.time.periodicity);
    const int averaged = period && period->cycles == 2 ? std::max(average, 2) : average;
    if (static_cast<int>(cycles.size()) < averaged)
      throw std::runtime_error("the indices average " + std::to_string(averaged) + " cycles (time.average_cycles = " +
                               std::to_string(average) + ") but only the last " + std::to_string(cycles.size()) +
                               " have an ejection");
    json indices = averaged > 1 ? mean_over_cycles(std::span(cycles).last(static_cast<std::size_t>(averaged))) : last;
    json& quality = indices["quality"];
    if (period) {
      quality["cycle_change"] = number_or_null(period->change_one_apart);
      quality["cycle_change_two_apart"] = number_or_null(period->change_two_apart);
      quality["period_cycles"] = period->cycles > 0 ? json(period->cycles) : json(nullptr);
      quality["periodic"] = period->cycles > 0;
    }
    quality["averaged_cycles"] = averaged;
    indices["case"] = job.spec.name;
    indices["grade"] = job.spec.grade ? json(*job.spec.grade) : json(nullptr);
    write_json_atomically(job.folder / "indices.json", indices);
    if (config.reference.body_fitted) {
      // The reference's solve counts in the case's runtime (not in the wall-time limit, which the
      // engine's steps check).
      const auto start = Clock::now();
      write_reference(job.folder, config, series);
      runtime += std::chrono::duration<double>(Clock::now() - start).count();
    }
    fs::remove(job.folder / "checkpoint.bin");
    outcome.runtime_s = runtime;
    write_json_atomically(job.folder / "status.json",
                          status_json(job, CaseStatus::complete, "", runtime, outcome.steps, &totals));
    outcome.complete = true;  // only once its status says so
  } catch (const std::bad_alloc&) {
    const int limit = job.spec.config.limits.memory_mb;
    outcome.reason = limit > 0 ? "out of memory: the case needs more than limits.memory_mb = " + std::to_string(limit) +
                                     " MB (raise it, or coarsen mesh.h)"
                               : "out of memory";
  } catch (const std::exception& e) {
    outcome.reason = e.what();
  }
  if (!outcome.complete) {
    outcome.runtime_s = runtime;
    if (outcome.reason.empty()) outcome.reason = "failed without a message";
    try {
      write_json_atomically(job.folder / "status.json", status_json(job, CaseStatus::failed, outcome.reason, runtime, 0));
    } catch (const std::exception& e) {
      outcome.reason += "; and its failed status could not be recorded: " + std::string(e.what());
    }
  }
  return outcome;
}

}  // namespace study
