// Benchmark of the FSI step on the paper's Test 1 (h = 1/n, θ_block = 45°, dt = 1e-3): during
// the opening phase (steps 21..220, the leaflet moves at every step) the mean time of a
// fluid-only step (tube without valve), an implicit FSI step (Aitken) and a geometry-explicit
// FSI step, with the mean and max coupling iterations; then the same for constant relaxation.
// Usage: fsi_step [n=32] [interval=10]   (refactorisation interval of the linear solver)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/structure/rigid_leaflet.hpp"

using namespace engine;
using Clock = std::chrono::steady_clock;

namespace {

struct Timing {
  double mean_ms = 0, mean_iterations = 0;
  int max_iterations = 0;
};

// kind: 0 fluid only, 1 implicit, 2 geometry-explicit; acceleration for kind 1.
Timing run(const Mesh& mesh, int interval, int kind, CouplingParams::Acceleration acceleration, double mu) {
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  FluidParams fp;
  fp.linear_solver.refactorisation_interval = interval;
  FluidSolver fluid(mesh, fp, channel_boundaries(bc));
  RigidLeafletParams lp;
  lp.block_deg = 45;
  RigidLeaflet leaflet(lp);
  FsiParams params;
  params.scheme = kind == 2 ? CouplingScheme::geometry_explicit : CouplingScheme::implicit;
  params.coupling.acceleration = acceleration;
  params.coupling.constant_relaxation = mu;
  params.coupling.max_iterations = 200;
  FsiSolver fsi(fluid, leaflet, params);
  std::vector<double> times;
  Timing t;
  const double dt = 1e-3;
  for (int n = 1; n <= 220; ++n) {
    const auto start = Clock::now();
    int iterations = 1;
    if (kind == 0)
      fluid.step(n * dt, dt);
    else
      iterations = fsi.step(n * dt, dt).coupling_iterations;
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (n > 20) {
      times.push_back(seconds);
      t.mean_iterations += iterations / 200.0;
      t.max_iterations = std::max(t.max_iterations, iterations);
    }
  }
  // Mean over the steps (refactorisation steps included) is the honest cost per step.
  double mean = 0;
  for (double s : times) mean += s / times.size();
  t.mean_ms = 1e3 * mean;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 32;
  const int interval = argc > 2 ? std::atoi(argv[2]) : 10;
  ChannelMeshParams mp;
  mp.h = 1.0 / n;
  const Mesh mesh = make_half_channel(mp);
  std::printf("h = 1/%d (%d vertices), refactorisation interval %d, steps 21..220 (opening phase), mean per step\n",
              n, mesh.num_vertices(), interval);
  std::printf("| variant | step [ms] | / fluid-only | mean iterations | max iterations |\n|---|---|---|---|---|\n");
  const Timing fluid = run(mesh, interval, 0, CouplingParams::Acceleration::aitken, 0);
  std::printf("| fluid only | %.2f | 1.00 | - | - |\n", fluid.mean_ms);
  const Timing direct = run(mesh, 1, 0, CouplingParams::Acceleration::aitken, 0);
  std::printf("| fluid only, fresh LU every step | %.2f | %.2f | - | - |\n", direct.mean_ms, direct.mean_ms / fluid.mean_ms);
  const auto row = [&](const char* name, const Timing& t) {
    std::printf("| %s | %.2f | %.2f | %.2f | %d |\n", name, t.mean_ms, t.mean_ms / fluid.mean_ms, t.mean_iterations,
                t.max_iterations);
    std::fflush(stdout);
  };
  row("geometry-explicit", run(mesh, interval, 2, CouplingParams::Acceleration::aitken, 0));
  row("implicit, Aitken", run(mesh, interval, 1, CouplingParams::Acceleration::aitken, 0));
  row("implicit, constant 1.0", run(mesh, interval, 1, CouplingParams::Acceleration::constant, 1.0));
  return 0;
}
