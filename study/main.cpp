// `study`: the command-line driver. Until the protocol-driven study exists (issue "The study
// driver"), it runs one case of the paper's Test 1 (SPEC §1): the straight tube with the rigid
// leaflet hinged at (2, 1), stops [θ_block, 90°], inlet pulse p_in(t), implicit FSI coupling with
// Aitken; `--no-valve` runs the tube without a valve. It writes the time series and ParaView files.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/common/errors.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/fluid_observers.hpp"
#include "engine/run/valve_geometry.hpp"
#include "engine/run/valve_run.hpp"

namespace {

// Plain periodic progress lines (one every ~5 s of wall time) and an end-of-run summary.
class Progress {
 public:
  Progress(const engine::TimeGrid& grid, bool quiet) : grid_(grid), quiet_(quiet) {}
  void step(const engine::FluidSolver& fluid, long n, const char* extra = "") {
    const auto& e = fluid.energy();
    viscous_ += grid_.dt * e.viscous_dissipation;
    numerical_ += grid_.dt * e.numerical_dissipation();
    worst_residual_ = std::max(worst_residual_, std::abs(e.residual()) / e.viscous_dissipation);
    const double elapsed = seconds();
    if (quiet_ || (elapsed < next_report_ && n != grid_.steps)) return;
    next_report_ = elapsed + 5.0;
    const double rate = n / elapsed;
    std::printf("t = %.3f s  step %ld/%ld  %.1f steps/s  ETA %.0f s%s\n", fluid.time(), n, grid_.steps, rate,
                (grid_.steps - n) / rate, extra);
    std::fflush(stdout);
  }
  void finish() const {
    std::printf("done in %.1f s: int P_visc dt = %.4e erg/cm, numerical dissipation %.4e erg/cm (%.1f %% of it), "
                "max |P_num|/P_visc = %.2e\n",
                seconds(), viscous_, numerical_, 100.0 * numerical_ / viscous_, worst_residual_);
  }

 private:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  engine::TimeGrid grid_;
  bool quiet_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double next_report_ = 5.0;
  double viscous_ = 0.0, numerical_ = 0.0, worst_residual_ = 0.0;
};

class FluidProgress : public engine::StepObserver {
 public:
  explicit FluidProgress(Progress& p) : p_(p) {}
  void on_step(const engine::FluidSolver& fluid, long n) override { p_.step(fluid, n); }
  void on_finish(const engine::FluidSolver&, bool completed) override {
    if (completed) p_.finish();
  }
  Progress& p_;
};

class ValveProgress : public engine::ValveObserver {
 public:
  ValveProgress(Progress& p, const engine::RigidLeaflet& leaflet) : p_(p), leaflet_(leaflet) {}
  void on_step(const engine::FsiSolver& fsi, long n) override {
    char extra[96];
    std::snprintf(extra, sizeof(extra), "  theta = %.2f deg  coupling iterations %d",
                  engine::RigidLeaflet::theta_deg(leaflet_.state()), fsi.report().coupling_iterations);
    p_.step(fsi.fluid(), n, extra);
  }
  void on_finish(const engine::FsiSolver&, bool completed) override {
    if (completed) p_.finish();
  }
  Progress& p_;
  const engine::RigidLeaflet& leaflet_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Aortic valve stenosis study harness. For now: one case of the paper's Test 1 (straight tube, rigid "
               "leaflet with stops, inlet pulse; SPEC §1), writing series.csv and ParaView fields."};
  app.set_version_flag("--version", std::string(AVS_VERSION));
  std::filesystem::path output = "results/paper_test1";
  int cycles = 1;
  double h = 1.0 / 32, dt = 1e-3, block_deg = 45.0;
  bool quiet = false, no_valve = false, sinus = false;
  app.add_option("-o,--output", output, "output folder")->capture_default_str();
  app.add_option("--cycles", cycles, "number of pulse periods (0.8 s each)")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--h", h, "mesh size [cm]")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--dt", dt, "time step [s]")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--block", block_deg, "opening stop theta_block [deg] (10, 20, 45: cases 1-3)")->capture_default_str();
  app.add_flag("--no-valve", no_valve, "the tube without a valve");
  app.add_flag("--sinus", sinus, "the aortic-sinus wall of Test 2 (a bulge just downstream of the hinge, SPEC §5)");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  CLI11_PARSE(app, argc, argv);

  try {
    engine::ChannelMeshParams mesh_params;
    mesh_params.h = h;
    if (sinus) mesh_params.wall_profile = engine::sinus_wall();
    const engine::Mesh mesh = engine::make_half_channel(mesh_params);
    const engine::PaperPulse pulse;
    engine::ChannelBoundaryOptions bc;
    bc.inlet_pressure = pulse;
    engine::FluidSolver fluid(mesh, engine::FluidParams{}, engine::channel_boundaries(bc));
    engine::TimeGrid grid;
    grid.dt = dt;
    grid.steps = std::lround(cycles * pulse.t4 / dt);
    const double last_cycle = (cycles - 1) * pulse.t4;
    const std::vector<double> snapshot_times{last_cycle + 0.25, last_cycle + 0.65, grid.time(grid.steps)};
    Progress progress(grid, quiet);
    if (!quiet)
      std::printf("%s: %d vertices, %d triangles, %ld steps of %g s -> %s\n",
                  no_valve ? "tube without valve" : "paper Test 1", mesh.num_vertices(), mesh.num_triangles(),
                  grid.steps, dt, output.string().c_str());
    if (no_valve) {
      engine::SeriesRecorder series(output / "series.csv", pulse);
      engine::SnapshotWriter snapshots(output, grid, snapshot_times);
      FluidProgress log(progress);
      engine::run_time_loop(fluid, grid, {&series, &snapshots, &log});
    } else {
      engine::RigidLeafletParams valve;
      valve.block_deg = block_deg;
      engine::check_leaflet_fits(valve, mesh);
      engine::RigidLeaflet leaflet(valve);
      engine::FsiSolver fsi(fluid, leaflet, engine::FsiParams{});
      engine::ValveSeriesRecorder series(output / "series.csv", mesh, leaflet, pulse, valve.hinge.x(), dt);
      engine::ValveSnapshotWriter snapshots(output, grid, snapshot_times);
      ValveProgress log(progress, leaflet);
      engine::run_valve(fsi, grid, {&series, &snapshots, &log});
    }
  } catch (const engine::InvalidInput& e) {
    std::fprintf(stderr, "study: invalid input: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
