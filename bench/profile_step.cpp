// One stretch of FSI steps under callgrind (scripts/profile_step.sh): the paper's Test 1
// (h = 1/n, θ_block = 45°, dt = 1e-3, enriched pressure) runs steps 1 .. first-1 without
// instrumentation, then steps first .. first+count-1 with it, so the profile holds only those
// steps (the leaflet moves in steps 21..150 of the opening, and rests on its stop from about 155).
// "fluid" profiles the tube without valve instead: the fluid-only step an FSI step is held to.
// Outside valgrind the client requests do nothing and the program just prints the step times.
// The time schemes: euler = the engine's default (Euler, the transient SUPG τ), bdf2 = a protocol's
// (BDF2 for fluid and leaflet, the steady τ).
// Usage: profile_step [n=32] [monolithic|bordered|adaptive|fluid] [implicit|explicit] [first=41] [count=10]
//                     [euler|bdf2] [cost=0]
// (cost > 0: the augmented LU refactorised by cost, LinearSolverParams::refactorisation_cost)
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/structure/rigid_leaflet.hpp"

using namespace engine;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 32;
  const std::string solve = argc > 2 ? argv[2] : "monolithic";
  const std::string scheme = argc > 3 ? argv[3] : "implicit";
  const int first = argc > 4 ? std::atoi(argv[4]) : 41;
  const int count = argc > 5 ? std::atoi(argv[5]) : 10;
  const std::string time = argc > 6 ? argv[6] : "euler";
  if (n < 2 || first < 1 || count < 1 || (solve != "monolithic" && solve != "bordered" && solve != "adaptive" && solve != "fluid") ||
      (scheme != "implicit" && scheme != "explicit") || (time != "euler" && time != "bdf2")) {
    std::fprintf(stderr,
                 "usage: profile_step [n=32] [monolithic|bordered|adaptive|fluid] [implicit|explicit] [first=41] [count=10] "
                 "[euler|bdf2] [cost=0]\n");
    return 2;
  }
  ChannelMeshParams mp;
  mp.h = 1.0 / n;
  const Mesh mesh = make_half_channel(mp);
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  const TimeScheme time_scheme = time == "bdf2" ? TimeScheme::bdf2 : TimeScheme::euler;
  FluidParams fp;
  fp.time_scheme = time_scheme;
  fp.supg_time_scale = time_scheme == TimeScheme::euler;
  if (solve != "fluid" && argc > 7) fp.linear_solver.refactorisation_cost = std::atof(argv[7]);
  FluidSolver fluid(mesh, fp, channel_boundaries(bc));
  RigidLeafletParams lp;
  lp.block_deg = 45;
  lp.time_scheme = time_scheme;
  RigidLeaflet leaflet(lp);
  FsiParams params;
  params.scheme = scheme == "explicit" ? CouplingScheme::geometry_explicit : CouplingScheme::implicit;
  params.augmented_solve = solve == "bordered"   ? AugmentedSolve::bordered
                          : solve == "adaptive" ? AugmentedSolve::adaptive
                                                : AugmentedSolve::monolithic;
  FsiSolver fsi(fluid, leaflet, params);
  const double dt = 1e-3;
  std::printf("h = 1/%d (%d vertices), %s, %s, %s, profiled steps %d..%d\n", n, mesh.num_vertices(), solve.c_str(),
              scheme.c_str(), time.c_str(), first, first + count - 1);
  // The linear solver's work so far: GMRES iterations, GMRES solves, direct solves, factorisations
  // (the fluid's counts for the tube, the augmented solver's for the valve).
  const auto work = [&]() -> std::array<long, 4> {
    if (solve == "fluid") {
      const SolverCounts& f = fluid.solver_counts();
      return {f.krylov_iterations, f.krylov_solves, f.direct_solves, f.factorisations};
    }
    const ConstrainedSolverCounts& c = fsi.linear_solver_counts();
    return {c.krylov_iterations, c.krylov_solves, c.direct_solves, c.factorisations};
  };
  for (int k = 1; k < first + count; ++k) {
    if (k == first) CALLGRIND_START_INSTRUMENTATION;
    const std::array<long, 4> before = work();
    const auto start = std::chrono::steady_clock::now();
    int iterations = 1;
    if (solve == "fluid")
      fluid.step(k * dt, dt);
    else
      iterations = fsi.step(k * dt, dt).coupling_iterations;
    const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::array<long, 4> after = work();
    const long gmres = after[0] - before[0], krylov_solves = after[1] - before[1], direct = after[2] - before[2],
               factorisations = after[3] - before[3];
    if (k >= first && solve == "fluid")
      std::printf("step %d: %.1f ms, GMRES %ld in %ld solves, direct %ld, factorisations %ld\n", k, ms, gmres,
                  krylov_solves, direct, factorisations);
    if (k >= first && solve != "fluid")
      std::printf("step %d: %.1f ms, theta %.3f deg, coupling iterations %d, GMRES %ld in %ld solves, direct %ld, "
                  "factorisations %ld\n",
                  k, ms, RigidLeaflet::theta_deg(leaflet.state()), iterations, gmres, krylov_solves, direct,
                  factorisations);
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  return 0;
}
