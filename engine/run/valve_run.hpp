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

void run_valve(FsiSolver& fsi, const TimeGrid& grid, const std::vector<ValveObserver*>& observers);

// The time series (docs/results.md "valve series"): one row per step.
class ValveSeriesRecorder : public ValveObserver {
 public:
  // dt: the run's time step (rates of the structure energy and clamp losses).
  ValveSeriesRecorder(std::filesystem::path file, const Mesh& mesh, const RigidLeaflet& leaflet,
                      TimeFunction inlet_pressure, double valve_section_x, double dt);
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
  FieldProbe probe_;
};

// Field snapshots (fields_<step>.vtu) and the surface with its multipliers (surface_<step>.vtp:
// the polyline through the hinge and the multiplier points, point data "multiplier" [dyn/cm],
// zero at the hinge), listed in fields.pvd as parts 0 and 1 at the steps nearest to `times`.
class ValveSnapshotWriter : public ValveObserver {
 public:
  ValveSnapshotWriter(std::filesystem::path folder, const TimeGrid& grid, const std::vector<double>& times);
  void on_step(const FsiSolver& fsi, long n) override;
  void write(const FsiSolver& fsi, long n);

 private:
  std::filesystem::path folder_;
  std::vector<long> steps_;
  PvdCollection collection_;
};

}  // namespace engine
