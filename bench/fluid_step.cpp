// Benchmark of one semi-implicit fluid step on the paper's tube (SPEC §1, pulse inlet) at four
// mesh sizes: median per-step time of assembly, numeric factorisation, solve and diagnostics
// (energy budget), against the floor: the same matrix factorised and solved by UMFPACK alone.
// Usage: fluid_step [steps=20] [interval=1] [n ...]  (n: cells per unit length, h = 1/n; default
// 16 32 64 128; interval: refactorisation interval, 1 = a fresh LU every step, k > 1 = GMRES
// preconditioned by the LU of every k-th step). Run with OPENBLAS_NUM_THREADS=1.
#include <umfpack.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench/bench_timing.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"

using namespace engine;
using bench::Clock;
using bench::median;
using bench::seconds;

namespace {

// UMFPACK alone on a copy of the step's matrix, with the solver's own settings (symmetric
// strategy, symbolic analysis done once): median of numeric factorisation + one solve.
double umfpack_floor(const SparseMatrix& a, const Eigen::VectorXd& b, int repeats) {
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_di_defaults(control);
  control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  void* symbolic = nullptr;
  umfpack_di_symbolic(a.rows(), a.cols(), a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), &symbolic, control, info);
  std::vector<double> times;
  Eigen::VectorXd x(b.size());
  for (int r = 0; r < repeats; ++r) {
    void* numeric = nullptr;
    const auto start = Clock::now();
    umfpack_di_numeric(a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), symbolic, &numeric, control, info);
    umfpack_di_solve(UMFPACK_A, a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), x.data(), b.data(), numeric,
                     control, info);
    times.push_back(seconds(start, Clock::now()));
    umfpack_di_free_numeric(&numeric);
  }
  umfpack_di_free_symbolic(&symbolic);
  return median(times);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20;
  const int interval = argc > 2 ? std::atoi(argv[2]) : 1;
  std::vector<int> levels;
  for (int i = 3; i < argc; ++i) levels.push_back(std::atoi(argv[i]));
  if (levels.empty()) levels = {16, 32, 64, 128};

  std::printf("refactorisation interval %d, %d timed steps per mesh (medians)\n", interval, steps);
  std::printf("| h | vertices | unknowns | assembly [ms] | factorisation [ms] | solve [ms] | diagnostics [ms] | "
              "step [ms] | UMFPACK floor [ms] | mean step/floor | assembly share | GMRES its/solve |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : levels) {
    ChannelMeshParams mp;
    mp.h = 1.0 / n;
    const Mesh mesh = make_half_channel(mp);
    ChannelBoundaryOptions bc;
    bc.inlet_pressure = PaperPulse{};
    FluidParams fluid;
    fluid.linear_solver.refactorisation_interval = interval;
    FluidSolver solver(mesh, fluid, channel_boundaries(bc));
    // Warm up into developed flow (20 steps), then time `steps` steps phase by phase.
    const double dt = 1e-3;
    long k = 0;
    for (; k < 20; ++k) solver.step((k + 1) * dt, dt);
    std::vector<double> assembly, factorisation, solve, diagnostics, total;
    for (int s = 0; s < steps; ++s, ++k) {
      const double t = (k + 1) * dt;
      const auto t0 = Clock::now();
      solver.assemble(t, dt);
      const auto t1 = Clock::now();
      if (solver.refactorises_at(k + 1)) solver.factorise();
      const auto t2 = Clock::now();
      const Eigen::VectorXd x = solver.solve(solver.rhs());
      const auto t3 = Clock::now();
      solver.accept(x, t);
      const auto t4 = Clock::now();
      assembly.push_back(seconds(t0, t1));
      factorisation.push_back(seconds(t1, t2));
      solve.push_back(seconds(t2, t3));
      diagnostics.push_back(seconds(t3, t4));
      total.push_back(seconds(t0, t4));
    }
    const auto counts = solver.solver_counts();
    solver.assemble((k + 1) * dt, dt);
    const double floor = umfpack_floor(solver.matrix(), solver.rhs(), std::max(steps / 2, 5));
    const double step = median(total);
    // Medians of factorisation and solve are per step; with interval > 1 the mean step is the
    // honest figure (most steps do not factorise), so print it too.
    double mean = 0.0;
    for (double t : total) mean += t / total.size();
    std::printf("| 1/%d | %d | %d | %.2f | %.2f | %.2f | %.2f | %.2f (mean %.2f) | %.2f | %.2f | %.1f %% | %.2f |\n", n,
                mesh.num_vertices(), 3 * mesh.num_vertices(), 1e3 * median(assembly), 1e3 * median(factorisation),
                1e3 * median(solve), 1e3 * median(diagnostics), 1e3 * step, 1e3 * mean, 1e3 * floor, mean / floor,
                100 * median(assembly) / step,
                counts.krylov_solves ? double(counts.krylov_iterations) / counts.krylov_solves : 0.0);
    std::fflush(stdout);
  }
  return 0;
}
