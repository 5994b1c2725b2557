#pragma once
// A valve run: the FSI time loop (t_n = t0 + n dt) with observers that own all output — the
// time series of the issue "The embedded valve" (every SPEC §3 energy term, the leaflet state,
// loads, coupling iterations) and the field + leaflet snapshots for ParaView.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/io/csv_writer.hpp"
#include "engine/io/vtk_writer.hpp"
#include "engine/probes/line_probe.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/run/time_loop.hpp"
#include "engine/structure/rigid_leaflet.hpp"

namespace engine {

class ValveObserver {
 public:
  virtual ~ValveObserver() = default;
  // After step n is accepted: fsi.fluid().time() == grid.time(n).
  virtual void on_step(const FsiSolver& fsi, long n) = 0;
  // Once at the end (completed = false when a step threw; the exception then propagates).
  virtual void on_finish(const FsiSolver& /*fsi*/, bool /*completed*/) {}
};

// Steps n = first_step..grid.steps (see run_steps in time_loop.hpp): first_step = 1 for a fresh
// run, k + 1 after read_checkpoint of step k (fsi.fluid().time() must be grid.time(k)).
void run_valve(FsiSolver& fsi, const TimeGrid& grid, const std::vector<ValveObserver*>& observers,
               long first_step = 1);

// The time series (docs/results.md "valve series"): one row per step.
class ValveSeriesRecorder : public ValveObserver {
 public:
  // dt: the run's time step (rates of the structure energy and clamp losses).
  // resume_step > 0: a run restarted from the checkpoint of that step — the series continues in
  // "<file>.partial" after that step's record (CsvMode::resume). Construct it after read_checkpoint:
  // dEs_dt of the next step needs E_s of the restored leaflet (a leaflet still in its initial state
  // is refused); its first step must be resume_step + 1.
  ValveSeriesRecorder(std::filesystem::path file, const Mesh& mesh, const RigidLeaflet& leaflet,
                      TimeFunction inlet_pressure, double valve_section_x, double dt, long resume_step = 0);
  void on_step(const FsiSolver& fsi, long n) override;
  void on_finish(const FsiSolver& fsi, bool completed) override;
  static std::vector<CsvColumn> columns();

 private:
  CsvWriter csv_;
  const RigidLeaflet& leaflet_;
  TimeFunction inlet_pressure_;
  double valve_section_x_;
  double dt_;
  double previous_structure_energy_;
  long resume_step_ = 0;  // until the first step after a restart
  FieldProbe probe_;
};

// Field snapshots (fields_<step>.vtu) and the surface with its multipliers (surface_<step>.vtp:
// the polyline through the hinge and the multiplier points, point data "multiplier" [dyn/cm],
// zero at the hinge), listed in fields.pvd as parts 0 and 1 at the steps nearest to `times`.
class ValveSnapshotWriter : public ValveObserver {
 public:
  // resume_step > 0: a restarted run; fields.pvd re-lists, in step order, the snapshots of steps
  // <= resume_step (step 0 and the requested steps) whose fields and surface files exist.
  ValveSnapshotWriter(std::filesystem::path folder, const TimeGrid& grid, const std::vector<double>& times,
                      long resume_step = 0);
  void on_step(const FsiSolver& fsi, long n) override;
  void write(const FsiSolver& fsi, long n);

 private:
  std::filesystem::path folder_;
  std::vector<long> steps_;
  PvdCollection collection_;
};

}  // namespace engine
