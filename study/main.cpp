// `study`: the command-line driver. Until the protocol-driven study exists (see the issue
// "The study driver"), it runs the project's default fluid case: the paper's straight tube
// without a valve (SPEC §1), inlet pulse p_in(t), writing the time series and ParaView fields.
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

namespace {

// Plain periodic progress lines (one every ~5 s of wall time) and an end-of-run summary.
class ProgressLog : public engine::StepObserver {
 public:
  ProgressLog(const engine::TimeGrid& grid, bool quiet) : grid_(grid), quiet_(quiet) {}
  void on_step(const engine::FluidSolver& solver, long n) override {
    const auto& e = solver.energy();
    viscous_ += grid_.dt * e.viscous_dissipation;
    numerical_ += grid_.dt * e.numerical_dissipation();
    worst_residual_ = std::max(worst_residual_, std::abs(e.residual()) / e.viscous_dissipation);
    const double elapsed = seconds();
    if (quiet_ || (elapsed < next_report_ && n != grid_.steps)) return;
    next_report_ = elapsed + 5.0;
    const double rate = n / elapsed;
    std::printf("t = %.3f s  step %ld/%ld  %.1f steps/s  ETA %.0f s\n", solver.time(), n, grid_.steps, rate,
                (grid_.steps - n) / rate);
    std::fflush(stdout);
  }
  void on_finish(const engine::FluidSolver&, bool completed) override {
    if (!completed) return;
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Aortic valve stenosis study harness. For now: the default fluid case (the paper's straight tube "
               "without a valve, inlet pulse p_in(t), SPEC §1), writing series.csv and ParaView fields."};
  app.set_version_flag("--version", std::string(AVS_VERSION));
  std::filesystem::path output = "results/default_fluid";
  int cycles = 1;
  double h = 1.0 / 32, dt = 1e-3;
  bool quiet = false;
  app.add_option("-o,--output", output, "output folder")->capture_default_str();
  app.add_option("--cycles", cycles, "number of pulse periods (0.8 s each)")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--h", h, "mesh size [cm]")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--dt", dt, "time step [s]")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  CLI11_PARSE(app, argc, argv);

  try {
    engine::ChannelMeshParams mesh_params;
    mesh_params.h = h;
    const engine::Mesh mesh = engine::make_half_channel(mesh_params);
    const engine::PaperPulse pulse;
    engine::ChannelBoundaryOptions bc;
    bc.inlet_pressure = pulse;
    engine::FluidSolver solver(mesh, engine::FluidParams{}, engine::channel_boundaries(bc));
    engine::TimeGrid grid;
    grid.dt = dt;
    grid.steps = std::lround(cycles * pulse.t4 / dt);
    const double last_cycle = (cycles - 1) * pulse.t4;
    engine::SeriesRecorder series(output / "series.csv", pulse);
    engine::SnapshotWriter snapshots(output, grid, {last_cycle + 0.25, last_cycle + 0.65, grid.time(grid.steps)});
    ProgressLog progress(grid, quiet);
    if (!quiet)
      std::printf("default fluid case: %d vertices, %d triangles, %ld steps of %g s -> %s\n", mesh.num_vertices(),
                  mesh.num_triangles(), grid.steps, dt, output.string().c_str());
    engine::run_time_loop(solver, grid, {&series, &snapshots, &progress});
  } catch (const engine::InvalidInput& e) {
    std::fprintf(stderr, "study: invalid input: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study: failed: %s\n", e.what());
    return 1;
  }
  return 0;
}
