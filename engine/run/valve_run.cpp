#include "engine/run/valve_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/common/errors.hpp"
#include "engine/run/fluid_observers.hpp"

namespace engine {

namespace {

std::string surface_file_name(long n) {
  char name[32];
  std::snprintf(name, sizeof(name), "surface_%06ld.vtp", n);
  return name;
}

}  // namespace

void run_valve(FsiSolver& fsi, const TimeGrid& grid, const std::vector<ValveObserver*>& observers, long first_step) {
  run_steps(fsi, fsi.fluid().time(), grid, observers, first_step);
}

std::vector<CsvColumn> ValveSeriesRecorder::columns() {
  const std::string power = "erg/(s cm)";
  return {{"step", "1"},          {"t", "s"},
          {"p_in", "dyn/cm^2"},   {"theta", "deg"},
          {"omega", "rad/s"},     {"tip_y", "cm"},
          {"contact", "1"},       {"Q_in", "cm^2/s"},
          {"Q_out", "cm^2/s"},    {"Q_valve", "cm^2/s"},
          {"E_k", "erg/cm"},      {"E_s", "erg/cm"},
          {"dEk_dt", power},      {"dEs_dt", power},
          {"P_in", power},        {"P_out", power},
          {"P_visc", power},      {"P_valve", power},
          {"D_time", power},      {"D_pstab", power},
          {"D_supg", power},      {"D_backflow", power},
          {"D_struct", power},    {"P_clamp", power},
          {"P_num", power},       {"leakage", "1"},
          {"moment", "dyn"},      {"F_x", "dyn/cm"},
          {"F_y", "dyn/cm"},      {"coupling_iterations", "1"},
          {"multiplier_condition", "1"}};
}

ValveSeriesRecorder::ValveSeriesRecorder(std::filesystem::path file, const Mesh& mesh, const RigidLeaflet& leaflet,
                                         TimeFunction inlet_pressure, double valve_section_x, double dt,
                                         long resume_step)
    : csv_(std::move(file), columns(), resume_step > 0 ? CsvMode::resume : CsvMode::create,
           static_cast<double>(resume_step)), leaflet_(leaflet), inlet_pressure_(std::move(inlet_pressure)),
      valve_section_x_(valve_section_x), dt_(dt), previous_structure_energy_(leaflet.kinetic_energy(leaflet.state())),
      probe_(mesh) {
  require(dt > 0.0, "time.dt", dt, "time step must be positive");
  if (resume_step > 0 && leaflet.state().time == leaflet.params().initial_time)
    throw InvalidInput("valve series resume step", std::to_string(resume_step),
                       "the leaflet is still in its initial state: construct the resumed series after read_checkpoint");
  resume_step_ = resume_step;
}

void ValveSeriesRecorder::on_step(const FsiSolver& fsi, long n) {
  if (resume_step_ > 0) {
    if (n != resume_step_ + 1)
      throw InvalidInput("first step of the resumed valve series", std::to_string(n),
                         "expected " + std::to_string(resume_step_ + 1) + " (the step after the checkpoint)");
    resume_step_ = 0;
  }
  const FluidSolver& fluid = fsi.fluid();
  const EnergyBudget& e = fluid.energy();
  const StructureState& s = leaflet_.state();
  const FsiStepReport& r = fsi.report();
  const double t = fluid.time();
  const double dt = dt_;
  const double structure_energy = leaflet_.kinetic_energy(s);
  const BoundaryFlux* inlet = e.boundary("inlet");
  const BoundaryFlux* outlet = e.boundary("outlet");
  const double q_in = -inlet->flow_rate;
  const double p_in = inlet_pressure_ ? inlet_pressure_(t) : 0.0;
  const double row[] = {static_cast<double>(n),
                        t,
                        p_in,
                        RigidLeaflet::theta_deg(s),
                        RigidLeaflet::omega(s),
                        leaflet_.tip(s).y(),
                        static_cast<double>(static_cast<int>(RigidLeaflet::contact(s))),
                        q_in,
                        outlet->flow_rate,
                        probe_.integrate_section(fluid.state(), valve_section_x_).flow_rate,
                        e.kinetic_energy,
                        structure_energy,
                        e.kinetic_energy_rate,
                        (structure_energy - previous_structure_energy_) / dt,
                        inlet->power_in(),
                        -outlet->power_in(),
                        e.viscous_dissipation,
                        e.constraint_power,
                        e.time_dissipation,
                        e.pressure_stabilisation,
                        e.supg_work,
                        e.backflow_dissipation(),
                        s.dissipation,
                        s.clamp_energy_loss / dt,
                        e.residual(),
                        p_in * q_in != 0.0 ? e.pressure_stabilisation / (p_in * q_in) : 0.0,
                        r.load.moment,
                        r.load.force.x(),
                        r.load.force.y(),
                        static_cast<double>(r.coupling_iterations),
                        r.multiplier_conditioning};
  previous_structure_energy_ = structure_energy;
  csv_.append(row);
}

void ValveSeriesRecorder::on_finish(const FsiSolver&, bool completed) {
  if (completed) csv_.commit();
}

ValveSnapshotWriter::ValveSnapshotWriter(std::filesystem::path folder, const TimeGrid& grid,
                                         const std::vector<double>& times, long resume_step)
    : folder_(std::move(folder)), steps_(snapshot_steps(grid, times)), collection_(folder_ / "fields.pvd") {
  for (const long n : resumed_snapshot_steps(steps_, resume_step)) {
    const std::string fields = fields_file_name(n), surface = surface_file_name(n);
    if (!std::filesystem::exists(folder_ / fields) || !std::filesystem::exists(folder_ / surface)) continue;
    collection_.add(grid.time(n), fields, 0);
    collection_.add(grid.time(n), surface, 1);
  }
}

void ValveSnapshotWriter::on_step(const FsiSolver& fsi, long n) {
  if (std::binary_search(steps_.begin(), steps_.end(), n)) write(fsi, n);
}

void ValveSnapshotWriter::write(const FsiSolver& fsi, long n) {
  const FluidSolver& fluid = fsi.fluid();
  const std::string fields = write_fluid_fields(folder_, fluid, n);
  const std::string surface = surface_file_name(n);
  const SurfaceInterpolation& k = fsi.interpolation();
  const Eigen::VectorXd& lambda = fsi.multipliers();
  std::vector<Point> points;
  std::vector<double> multiplier;
  const bool closed = fsi.params().closed_surface;
  if (!closed) {  // the open leaflet starts at its hinge, which carries no multiplier point
    points.push_back(fsi.structure().surface(fsi.structure().state()).front());
    multiplier.insert(multiplier.end(), {0.0, 0.0});
  }
  for (int i = 0; i < k.size(); ++i) {
    points.push_back(k.points[i]);
    multiplier.insert(multiplier.end(), {lambda[2 * i], lambda[2 * i + 1]});
  }
  write_vtp_polyline(folder_ / surface, points, closed, {{"multiplier", 2, multiplier}});
  collection_.add(fluid.time(), fields, 0);
  collection_.add(fluid.time(), surface, 1);
}

}  // namespace engine
