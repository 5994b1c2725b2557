#pragma once
// Field snapshots for ParaView: fields_<step>.vtu (velocity, pressure, vorticity) and, with a
// structure, surface_<step>.vtp (the polyline with its multipliers, point data "multiplier"
// [dyn/cm]), listed in fields.pvd as parts 0 and 1, at the steps nearest to the requested times
// (step 0 is the initial state; in a steady run, the steady state).
#include <filesystem>
#include <vector>

#include "engine/io/vtk_writer.hpp"
#include "engine/run/observer.hpp"

namespace engine {

class SnapshotWriter final : public Observer {
 public:
  SnapshotWriter(std::filesystem::path folder, std::vector<double> times);
  // A resumed run re-lists, in step order, the snapshots of the steps up to its checkpoint
  // (step 0 and the requested ones) whose files exist.
  void on_start(const RunStart& start) override;
  void on_step(const StepView& step) override;
  // A completed run leaves fields.pvd even when it wrote no snapshot (a periodicity stop before
  // the first requested time): an empty collection, not a missing file.
  void on_end(RunEnd end) override;

 private:
  void write(long n, double t, const FluidSolver& fluid, const SurfaceView* surface);

  std::filesystem::path folder_;
  std::vector<double> times_;
  std::vector<long> steps_;
  PvdCollection collection_;
};

}  // namespace engine
