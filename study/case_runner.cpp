#include "study/case_runner.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "engine/common/errors.hpp"
#include "engine/io/vtk_writer.hpp"
#include "engine/run/checkpoint.hpp"
#include "engine/run/fluid_observers.hpp"
#include "engine/run/steady_valve.hpp"
#include "engine/run/valve_run.hpp"
#include "study/case_indices.hpp"
#include "study/case_setup.hpp"
#include "study/code_version.hpp"
#include "study/config_hash.hpp"
#include "study/json_io.hpp"
#include "study/section_plan.hpp"
#include "study/section_recorder.hpp"

namespace study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

// The files a complete case holds (besides the snapshots listed in fields.pvd).
const char* const kCaseFiles[] = {"case.json", "status.json", "sections.csv", "axis.csv", "profiles.csv",
                                  "series.csv", "indices.json", "fields.pvd"};

json status_json(const CaseJob& job, const std::string& status, const std::string& reason, double runtime,
                 long steps) {
  return {{"schema_version", 1}, {"status", status}, {"reason", reason}, {"runtime_s", runtime},
          {"steps", steps},      {"config_hash", case_hash(job.resolved)}, {"code_version", code_version()}};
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
  if (!is_case) throw engine::Error(folder.string() + ": exists and is not a case folder; refusing to overwrite it");
  for (const auto& entry : fs::directory_iterator(folder)) fs::remove_all(entry.path());
}

// Progress lines and the wall-time limit, checked after every step.
class Watch : public engine::ValveObserver {
 public:
  Watch(const CaseJob& job, const engine::TimeGrid& grid, const ProgressSink& sink, double previous_runtime,
        long first_step)
      : limit_(job.config.limits.wall_time_s), grid_(grid), sink_(sink), previous_(previous_runtime),
        first_step_(first_step) {}
  void on_step(const engine::FsiSolver& fsi, long n) override { check(fsi.fluid().time(), n); }
  void check(double time, long n) {
    const double elapsed = seconds();
    if (previous_ + elapsed > limit_)
      throw engine::Error("wall-time limit limits.wall_time_s = " + engine::to_text(limit_) + " s exceeded at t = " +
                          engine::to_text(time) + " s (step " + std::to_string(n) + " of " +
                          std::to_string(grid_.steps) + ")");
    if (sink_ && (elapsed >= next_ || n == grid_.steps)) {
      next_ = elapsed + 1.0;
      sink_({time, grid_.time(grid_.steps), n, grid_.steps, (n - first_step_ + 1) / std::max(elapsed, 1e-9)});
    }
  }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double runtime() const { return previous_ + seconds(); }

 private:
  double limit_;
  engine::TimeGrid grid_;
  ProgressSink sink_;
  double previous_;
  long first_step_;
  Clock::time_point start_ = Clock::now();
  double next_ = 0.0;
};

class SectionObserver : public engine::ValveObserver {
 public:
  explicit SectionObserver(SectionRecorder& r) : r_(r) {}
  void on_step(const engine::FsiSolver& fsi, long n) override { r_.record(fsi.fluid(), n); }
  void on_finish(const engine::FsiSolver&, bool completed) override { r_.finish(completed); }
  SectionRecorder& r_;
};

// The steps of the last cycle: from t_end - T (inclusive) to the end.
long first_recorded_step(const CaseConfig& config, const engine::TimeGrid& grid) {
  const long period_steps = std::lround(inlet_period(config) / grid.dt);
  return std::max(1L, grid.steps - period_steps);
}

// A transient valve case; returns the steps done.
long run_transient(const CaseJob& job, const ProgressSink& progress, bool resume, double& runtime) {
  const CaseConfig& config = job.config;
  CaseModel model(config);
  const fs::path& folder = job.folder;
  const fs::path checkpoint = folder / "checkpoint.bin";
  long resume_step = 0;
  double previous_runtime = 0;
  SectionPlan plan = plan_sections(config);
  std::vector<double> recorder_state;
  if (resume) {
    engine::CheckpointContent content = engine::read_checkpoint(checkpoint, *model.fsi);
    resume_step = content.step;
    if (content.extra.empty()) throw engine::CheckpointError(checkpoint.string() + ": no runtime in the checkpoint");
    previous_runtime = content.extra.back();
    recorder_state.assign(content.extra.begin(), content.extra.end() - 1);
  }
  const std::vector<long> snapshots = engine::snapshot_steps(model.grid, config.output.snapshot_times);
  engine::ValveSeriesRecorder series(folder / "series.csv", model.mesh, *model.leaflet, model.inlet,
                                     config.valve.hinge_x, config.time.dt, resume_step);
  engine::ValveSnapshotWriter fields(folder, model.grid, config.output.snapshot_times, resume_step);
  SectionRecorder sections(folder, model.mesh, config, plan, first_recorded_step(config, model.grid), snapshots,
                           resume_step);
  if (resume) sections.restore(recorder_state);
  SectionObserver section_observer(sections);
  Watch watch(job, model.grid, progress, previous_runtime, resume_step + 1);
  std::vector<engine::ValveObserver*> observers{&series, &fields, &section_observer};
  std::unique_ptr<engine::CheckpointObserver> checkpoints;
  if (config.output.checkpoint_every > 0) {
    checkpoints = std::make_unique<engine::CheckpointObserver>(checkpoint, *model.fsi, config.output.checkpoint_every,
                                                               [&] {
                                                                 std::vector<double> extra = sections.save();
                                                                 extra.push_back(watch.runtime());
                                                                 return extra;
                                                               });
    observers.push_back(checkpoints.get());
  }
  observers.push_back(&watch);
  try {
    engine::run_valve(*model.fsi, model.grid, observers, resume_step + 1);
  } catch (...) {
    runtime = watch.runtime();
    throw;
  }
  runtime = watch.runtime();
  return model.grid.steps;
}

// The steady Stokes case past a fixed leaflet: one solve, written as a state held over [0, 1].
long run_steady(const CaseJob& job, double& runtime) {
  const auto start = Clock::now();
  const CaseConfig& config = job.config;
  CaseModel model(config);
  const fs::path& folder = job.folder;
  const engine::SteadyValveSolution s = engine::solve_steady_valve(*model.fluid, *model.leaflet, fsi_params(config));
  const engine::FluidSolver& fluid = *model.fluid;
  const engine::EnergyBudget& e = fluid.energy();
  // Snapshot: the fields and the leaflet with its multipliers.
  {
    const std::string fields = engine::write_fluid_fields(folder, fluid, 0);
    std::vector<engine::Point> points{model.leaflet->surface(model.leaflet->state()).front()};
    std::vector<double> multiplier{0.0, 0.0};
    for (int i = 0; i < s.interpolation.size(); ++i) {
      points.push_back(s.interpolation.points[i]);
      multiplier.insert(multiplier.end(), {s.multipliers[2 * i], s.multipliers[2 * i + 1]});
    }
    engine::write_vtp_polyline(folder / "surface_000000.vtp", points, false, {{"multiplier", 2, multiplier}});
    engine::PvdCollection pvd(folder / "fields.pvd");
    pvd.add(0.0, fields, 0);
    pvd.add(0.0, "surface_000000.vtp", 1);
  }
  // The series: the steady state twice (t = 0 and 1), so that cycle integrals are its rates.
  {
    engine::CsvWriter csv(folder / "series.csv", engine::ValveSeriesRecorder::columns());
    const engine::BoundaryFlux* inlet = e.boundary("inlet");
    const engine::BoundaryFlux* outlet = e.boundary("outlet");
    const double q_in = -inlet->flow_rate;
    const double p_in = model.inlet(0.0);
    const engine::FieldProbe probe(model.mesh);
    const double q_valve = probe.integrate_section(fluid.state(), config.valve.hinge_x).flow_rate;
    const double theta = config.valve.fixed_deg;
    for (int k = 0; k < 2; ++k) {
      const double row[] = {static_cast<double>(k), static_cast<double>(k), p_in, theta, 0.0,
                            model.leaflet->tip(model.leaflet->state()).y(), 0.0, q_in, outlet->flow_rate, q_valve,
                            e.kinetic_energy, 0.0, 0.0, 0.0, inlet->power_in(), -outlet->power_in(),
                            e.viscous_dissipation, e.constraint_power, 0.0, e.pressure_stabilisation, e.supg_work,
                            e.backflow_dissipation(), 0.0, 0.0, e.residual(),
                            p_in * q_in != 0.0 ? e.pressure_stabilisation / (p_in * q_in) : 0.0, s.load.moment,
                            s.load.force.x(), s.load.force.y(), 0.0, s.multiplier_conditioning};
      csv.append(row);
    }
    csv.commit();
  }
  SectionRecorder sections(folder, model.mesh, config, plan_sections(config), 0, {0});
  sections.record(fluid, 0, 0.0);
  sections.record(fluid, 1, 1.0);
  sections.finish(true);
  runtime = std::chrono::duration<double>(Clock::now() - start).count();
  return 1;
}

}  // namespace

std::string code_version() { return AVS_CODE_VERSION; }

std::string case_hash(const json& resolved) { return config_hash(resolved.dump(), code_version()); }

bool case_is_complete(const CaseJob& job) {
  const auto status = read_status(job.folder);
  if (!status || status->value("status", "") != "complete") return false;
  if (status->value("config_hash", "") != case_hash(job.resolved) || status->value("code_version", "") != code_version())
    return false;
  for (const char* file : kCaseFiles)
    if (!fs::exists(job.folder / file)) return false;
  return true;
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
  const bool resumable = status && status->value("status", "") == "running" &&
                         status->value("config_hash", "") == case_hash(job.resolved) &&
                         status->value("code_version", "") == code_version() &&
                         fs::exists(job.folder / "checkpoint.bin") && job.config.time.mode == TimeMode::transient;
  double runtime = 0;
  try {
    if (!resumable) {
      clear_case_folder(job.folder);
      fs::create_directories(job.folder);
      json case_json{{"schema_version", 1},          {"name", job.name},
                     {"grade", job.grade ? json(*job.grade) : json(nullptr)},
                     {"code_version", code_version()}, {"config_hash", case_hash(job.resolved)},
                     {"config", job.resolved}};
      write_json_atomically(job.folder / "case.json", case_json);
    }
    write_json_atomically(job.folder / "status.json", status_json(job, "running", "", 0.0, 0));
    outcome.resumed = resumable;
    if (job.config.valve.mode == ValveMode::none)
      throw engine::InvalidInput("valve.mode", "none", "the study runner computes the indices of valve cases only");
    outcome.steps = job.config.time.mode == TimeMode::steady ? run_steady(job, runtime)
                                                             : run_transient(job, progress, resumable, runtime);
    const CsvTable sections = read_csv_table(job.folder / "sections.csv");
    const CsvTable series = read_csv_table(job.folder / "series.csv");
    json indices = compute_indices(job.config, plan_sections(job.config), sections, series);
    indices["case"] = job.name;
    indices["grade"] = job.grade ? json(*job.grade) : json(nullptr);
    write_json_atomically(job.folder / "indices.json", indices);
    fs::remove(job.folder / "checkpoint.bin");
    outcome.complete = true;
    outcome.runtime_s = runtime;
    write_json_atomically(job.folder / "status.json", status_json(job, "complete", "", runtime, outcome.steps));
  } catch (const std::exception& e) {
    outcome.complete = false;
    outcome.reason = e.what();
    outcome.runtime_s = runtime;
    try {
      write_json_atomically(job.folder / "status.json", status_json(job, "failed", outcome.reason, runtime, 0));
    } catch (const std::exception&) {
    }
  }
  return outcome;
}

}  // namespace study
