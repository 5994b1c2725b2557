#include "engine/run/fluid_observers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/common/errors.hpp"

namespace engine {

std::vector<CsvColumn> SeriesRecorder::columns() {
  const std::string power = "erg/(s cm)";
  return {{"step", "1"},           {"t", "s"},
          {"p_in", "dyn/cm^2"},    {"Q_in", "cm^2/s"},
          {"Q_out", "cm^2/s"},     {"E_k", "erg/cm"},
          {"dEk_dt", power},       {"P_in", power},
          {"P_out", power},        {"P_visc", power},
          {"D_time", power},       {"D_pstab", power},
          {"D_supg", power},       {"D_backflow", power},
          {"P_num", power}};
}

SeriesRecorder::SeriesRecorder(std::filesystem::path file, TimeFunction inlet_pressure, std::string inlet_tag,
                               std::string outlet_tag, long resume_step)
    : csv_(std::move(file), columns(), resume_step > 0 ? CsvMode::resume : CsvMode::create,
           static_cast<double>(resume_step)), inlet_pressure_(std::move(inlet_pressure)),
      inlet_tag_(std::move(inlet_tag)), outlet_tag_(std::move(outlet_tag)), resume_step_(resume_step) {}

void SeriesRecorder::on_step(const FluidSolver& solver, long n) {
  if (resume_step_ > 0) {
    if (n != resume_step_ + 1)
      throw InvalidInput("first step of the resumed series", std::to_string(n),
                         "expected " + std::to_string(resume_step_ + 1) + " (the step after the checkpoint)");
    resume_step_ = 0;
  }
  const EnergyBudget& e = solver.energy();
  const BoundaryFlux* inlet = e.boundary(inlet_tag_);
  const BoundaryFlux* outlet = e.boundary(outlet_tag_);
  if (!inlet || !outlet) throw InvalidInput("series boundary tags", inlet_tag_ + ", " + outlet_tag_, "not in the run");
  const double t = solver.time();
  const double row[] = {static_cast<double>(n),
                        t,
                        inlet_pressure_ ? inlet_pressure_(t) : 0.0,
                        -inlet->flow_rate,
                        outlet->flow_rate,
                        e.kinetic_energy,
                        e.kinetic_energy_rate,
                        inlet->power_in(),
                        -outlet->power_in(),
                        e.viscous_dissipation,
                        e.time_dissipation,
                        e.pressure_stabilisation,
                        e.supg_work,
                        e.backflow_dissipation(),
                        e.residual()};
  csv_.append(row);
}

void SeriesRecorder::on_finish(const FluidSolver&, bool completed) {
  if (completed) csv_.commit();
}

SnapshotWriter::SnapshotWriter(std::filesystem::path folder, const TimeGrid& grid, const std::vector<double>& times,
                               long resume_step)
    : folder_(std::move(folder)), steps_(snapshot_steps(grid, times)), collection_(folder_ / "fields.pvd") {
  for (const long n : resumed_snapshot_steps(steps_, resume_step))
    if (std::filesystem::exists(folder_ / fields_file_name(n))) collection_.add(grid.time(n), fields_file_name(n));
}

std::string fields_file_name(long n) {
  char name[32];
  std::snprintf(name, sizeof(name), "fields_%06ld.vtu", n);
  return name;
}

std::vector<long> resumed_snapshot_steps(const std::vector<long>& steps, long resume_step) {
  std::vector<long> relisted;
  if (resume_step <= 0) return relisted;
  relisted.push_back(0);
  for (const long n : steps)
    if (n > 0 && n <= resume_step) relisted.push_back(n);
  return relisted;
}

void SnapshotWriter::on_step(const FluidSolver& solver, long n) {
  if (std::binary_search(steps_.begin(), steps_.end(), n)) write(solver, n);
}

std::string write_fluid_fields(const std::filesystem::path& folder, const FluidSolver& solver, long n) {
  const std::string name = fields_file_name(n);
  const std::vector<double> velocity = solver.velocity_field();
  const Eigen::VectorXd pressure = solver.pressure();
  const std::vector<double> vorticity = solver.vorticity();
  write_vtu(folder / name, solver.mesh(),
            {{"velocity", 2, velocity},
             {"pressure", 1, std::span<const double>(pressure.data(), static_cast<std::size_t>(pressure.size()))},
             {"vorticity", 1, vorticity}});
  return name;
}

void SnapshotWriter::write(const FluidSolver& solver, long n) {
  collection_.add(solver.time(), write_fluid_fields(folder_, solver, n));
}

}  // namespace engine
