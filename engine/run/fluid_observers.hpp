#pragma once
// Observers of a fluid-only channel run: the time series as CSV (docs/results.md) and field
// snapshots as VTU + PVD for ParaView.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/io/csv_writer.hpp"
#include "engine/io/vtk_writer.hpp"
#include "engine/run/time_loop.hpp"

namespace engine {

// One row per step: step, t, p_in, flow rates, every energy term of SPEC §3. Inlet and outlet
// are the boundary tags whose power is reported as P_in and P_out.
class SeriesRecorder : public StepObserver {
 public:
  // resume_step > 0: a run restarted from the checkpoint of that step — the series continues in
  // "<file>.partial" after that step's record (CsvMode::resume).
  SeriesRecorder(std::filesystem::path file, TimeFunction inlet_pressure, std::string inlet_tag = "inlet",
                 std::string outlet_tag = "outlet", long resume_step = 0);
  void on_step(const FluidSolver& solver, long n) override;
  // Commits the CSV (renames the .partial file) when the run completed.
  void on_finish(const FluidSolver& solver, bool completed) override;
  static std::vector<CsvColumn> columns();

 private:
  CsvWriter csv_;
  TimeFunction inlet_pressure_;
  std::string inlet_tag_, outlet_tag_;
  long resume_step_ = 0;  // until the first step after a restart
};

// Writes velocity, pressure and vorticity of the current state to `folder`/fields_<n>.vtu
// (n with 6 digits) and returns the file name; shared by the fluid and valve snapshot writers.
std::string write_fluid_fields(const std::filesystem::path& folder, const FluidSolver& solver, long n);
// "fields_<n>.vtu", n with 6 digits.
std::string fields_file_name(long n);
// The snapshot steps a resumed writer re-lists: 0 (the initial state, if written) and the
// requested steps <= resume_step, ascending; none when resume_step <= 0.
std::vector<long> resumed_snapshot_steps(const std::vector<long>& steps, long resume_step);

// Writes velocity, pressure and vorticity at the steps closest to the requested times
// (fields_<step>.vtu) and lists them in fields.pvd, in `folder`.
class SnapshotWriter : public StepObserver {
 public:
  // resume_step > 0: a restarted run; fields.pvd re-lists, in step order, the snapshots of steps
  // <= resume_step (step 0 and the requested steps) whose files exist.
  SnapshotWriter(std::filesystem::path folder, const TimeGrid& grid, const std::vector<double>& times,
                 long resume_step = 0);
  void on_step(const FluidSolver& solver, long n) override;
  // Writes the current state as a snapshot now (also used for the initial state).
  void write(const FluidSolver& solver, long n);

 private:
  std::filesystem::path folder_;
  std::vector<long> steps_;  // sorted step indices to write
  PvdCollection collection_;
};

}  // namespace engine
