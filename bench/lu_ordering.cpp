// The fill-reducing ordering of the fluid block's LU, on the straight channel and on the
// aortic-sinus channel of the default study (the study's dearest case): for each UMFPACK ordering
// and strategy, the entries of L and U, the factorisation's flops (UMFPACK's own counts:
// repeatable) and the median time of a numeric factorisation and of one solve. The fluid matrix
// is the paper tube's after 20 steps (BDF2, the steady SUPG τ: a protocol's defaults).
// Usage: lu_ordering [n=32] [repeats=5]   (h = 1/n). Run with OPENBLAS_NUM_THREADS=1.
#include <umfpack.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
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

struct Ordering {
  const char* name;
  double strategy, ordering;
};

void report(const char* mesh_name, const Mesh& mesh, const SparseMatrix& a, const Eigen::VectorXd& b, int repeats) {
  const Ordering orderings[] = {
      {"symmetric, AMD (the engine's: UMFPACK's default ordering)", UMFPACK_STRATEGY_SYMMETRIC, UMFPACK_ORDERING_AMD},
      {"symmetric, CHOLMOD (AMD, then METIS if it fills much)", UMFPACK_STRATEGY_SYMMETRIC, UMFPACK_ORDERING_CHOLMOD},
      {"symmetric, METIS", UMFPACK_STRATEGY_SYMMETRIC, UMFPACK_ORDERING_METIS},
      {"unsymmetric, COLAMD", UMFPACK_STRATEGY_UNSYMMETRIC, UMFPACK_ORDERING_AMD},
      {"unsymmetric, METIS", UMFPACK_STRATEGY_UNSYMMETRIC, UMFPACK_ORDERING_METIS},
  };
  for (const Ordering& o : orderings) {
    double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
    umfpack_di_defaults(control);
    control[UMFPACK_STRATEGY] = o.strategy;
    control[UMFPACK_ORDERING] = o.ordering;
    control[UMFPACK_IRSTEP] = 0;
    void* symbolic = nullptr;
    if (umfpack_di_symbolic(a.rows(), a.cols(), a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), &symbolic, control,
                            info) != UMFPACK_OK) {
      std::printf("| %s | %s | symbolic analysis failed |\n", mesh_name, o.name);
      continue;
    }
    std::vector<double> factor_times, solve_times;
    double lnz = 0, unz = 0, flops = 0;
    Eigen::VectorXd x(b.size());
    for (int r = 0; r < repeats; ++r) {
      void* numeric = nullptr;
      const auto t0 = Clock::now();
      umfpack_di_numeric(a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), symbolic, &numeric, control, info);
      const auto t1 = Clock::now();
      lnz = info[UMFPACK_LNZ];
      unz = info[UMFPACK_UNZ];
      flops = info[UMFPACK_FLOPS];
      umfpack_di_solve(UMFPACK_A, a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), x.data(), b.data(), numeric,
                       control, info);
      const auto t2 = Clock::now();
      factor_times.push_back(seconds(t0, t1));
      solve_times.push_back(seconds(t1, t2));
      umfpack_di_free_numeric(&numeric);
    }
    umfpack_di_free_symbolic(&symbolic);
    std::printf("| %s | %d | %s | %.3g | %.3g | %.2f | %.2f |\n", mesh_name, mesh.num_vertices(), o.name, lnz + unz,
                flops, 1e3 * median(factor_times), 1e3 * median(solve_times));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 32;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  if (n < 2 || repeats < 1) {
    std::fprintf(stderr, "usage: lu_ordering [n=32] [repeats=5]\n");
    return 2;
  }
  std::printf("h = 1/%d, %d repeats (medians)\n", n, repeats);
  std::printf("| channel | vertices | strategy, ordering | nnz(L + U) | flops | numeric factorisation [ms] | solve [ms] |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const bool sinus : {false, true}) {
    ChannelMeshParams mp;
    mp.h = 1.0 / n;
    // The default study's sinus (geometry defaults of a protocol): x in [2, 3.6], amplitude 0.35.
    if (sinus)
      mp.wall_profile = [](double x) {
        if (x < 2.0 || x > 3.6) return 1.0;
        const double s = std::sin(std::numbers::pi * (x - 2.0) / 1.6);
        return 1.0 + 0.35 * s * s;
      };
    const Mesh mesh = make_half_channel(mp);
    ChannelBoundaryOptions bc;
    bc.inlet_pressure = PaperPulse{};
    FluidParams fp;
    fp.time_scheme = TimeScheme::bdf2;
    fp.supg_time_scale = false;
    FluidSolver solver(mesh, fp, channel_boundaries(bc));
    const double dt = 1e-3;
    for (int k = 1; k <= 20; ++k) solver.step(k * dt, dt);
    solver.assemble(21 * dt, dt);
    report(sinus ? "sinus" : "straight", mesh, solver.matrix(), solver.rhs(), repeats);
  }
  return 0;
}
