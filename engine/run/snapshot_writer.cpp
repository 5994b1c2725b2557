#include "engine/run/snapshot_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <span>

namespace engine {

namespace {

std::string numbered(const char* pattern, long n) {
  char name[40];
  std::snprintf(name, sizeof(name), pattern, n);
  return name;
}
std::string fields_file(long n) { return numbered("fields_%06ld.vtu", n); }
std::string surface_file(long n) { return numbered("surface_%06ld.vtp", n); }

}  // namespace

SnapshotWriter::SnapshotWriter(std::filesystem::path folder, std::vector<double> times)
    : folder_(std::move(folder)), times_(std::move(times)), collection_(folder_ / "fields.pvd") {}

void SnapshotWriter::on_start(const RunStart& start) {
  steps_ = snapshot_steps(start.grid, times_);
  const bool surface = start.surface != nullptr;
  if (start.resumed) {
    const long restored = start.first_step - 1;
    std::vector<long> relisted{0};
    for (const long n : steps_)
      if (n > 0 && n <= restored) relisted.push_back(n);
    for (const long n : relisted) {
      if (!std::filesystem::exists(folder_ / fields_file(n))) continue;
      if (surface && !std::filesystem::exists(folder_ / surface_file(n))) continue;
      collection_.add(start.grid.time(n), fields_file(n), 0);
      if (surface) collection_.add(start.grid.time(n), surface_file(n), 1);
    }
    return;
  }
  // Step 0 of a transient run is the initial state, before any step is reported.
  if (start.first_step == 1 && std::binary_search(steps_.begin(), steps_.end(), 0L))
    write(0, start.grid.time(0), start.fluid, start.surface);
}

void SnapshotWriter::on_step(const StepView& step) {
  if (std::binary_search(steps_.begin(), steps_.end(), step.record.step))
    write(step.record.step, step.record.t, step.fluid, step.surface);
}

void SnapshotWriter::on_end(RunEnd end) {
  if (end == RunEnd::completed) collection_.write();
}

void SnapshotWriter::write(long n, double t, const FluidSolver& fluid, const SurfaceView* surface) {
  const std::vector<double> velocity = fluid.velocity_field();
  const Eigen::VectorXd pressure = fluid.pressure();
  const std::vector<double> vorticity = fluid.vorticity();
  write_vtu(folder_ / fields_file(n), fluid.mesh(),
            {{"velocity", 2, velocity},
             {"pressure", 1, std::span<const double>(pressure.data(), static_cast<std::size_t>(pressure.size()))},
             {"vorticity", 1, vorticity}});
  collection_.add(t, fields_file(n), 0);
  if (!surface) return;
  write_vtp_polyline(folder_ / surface_file(n), surface->points, surface->closed,
                     {{"multiplier", 2, surface->multipliers}});
  collection_.add(t, surface_file(n), 1);
}

}  // namespace engine
