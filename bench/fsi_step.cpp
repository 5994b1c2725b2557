// Benchmark of the FSI step on the paper's Test 1 (h = 1/n, θ_block = 45°, dt = 1e-3): during
// the opening phase (steps 21..220: the leaflet opens, then rests on its stop; from step 155 at 1/16)
// the mean time of a fluid-only step (tube without valve), an implicit FSI step (Aitken) and a
// geometry-explicit FSI step (bordered: also by its two solves, FsiParams::joint_velocity_solve off), with the mean and max coupling iterations; then the same for
// constant relaxation. Each FSI variant with the bordered solve and the monolithic one (the
// default: the augmented LU, refactorised in every step in which the leaflet moved).
// Usage: fsi_step [n=32] [interval=10] [all|bordered|monolithic|both|adaptive] [cycle|opening|short] [r=1]
//                 [euler|bdf2] [need=0] [cost=0]
// (refactorisation interval of the linear solver; "all" adds constant relaxation,
// bordered/monolithic run only that solve (both and all add the adaptive one: bordered while the
// leaflet moves, monolithic while it rests; "adaptive" runs the three geometry-explicit rows and the
// adaptive implicit one); "cycle" times steps 1..800, the whole first cycle with
// its rest phases on the stops; "short" times steps 21..60 of the opening, for the fine meshes;
// r > 1: the Gmsh channel with cells h / r in the leaflet's sweep; the time scheme of fluid and
// leaflet: euler = the engine's default (Euler, the transient SUPG τ), bdf2 = a protocol's (BDF2,
// the steady τ); need > 0: the bordered FSI steps refactorise by need,
// LinearSolverParams::refactorise_above_iterations = need, with `interval` the most steps on one
// factorisation (the fluid-only rows keep the step schedule); cost > 0: while the augmented LU
// serves (monolithic, adaptive at rest) refactorise by cost, LinearSolverParams::refactorisation_cost = cost)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/structure/rigid_leaflet.hpp"

using namespace engine;
using Clock = std::chrono::steady_clock;

namespace {

int first_step = 21, last_step = 220;  // the opening phase; "cycle": 1..800, the whole first cycle
TimeScheme time_scheme = TimeScheme::euler;
int refactorise_above_iterations = 0;
double refactorisation_cost = 0;

struct Timing {
  double mean_ms = 0, mean_iterations = 0;
  int max_iterations = 0;
  double krylov_per_solve = 0, solves_per_step = 0, factorisations = 0, column_solves_per_step = 0;
};

// kind: 0 fluid only, 1 implicit, 2 geometry-explicit (fluid and ω in one solve), 3 geometry-explicit
// by the two solves and the secant; acceleration for kind 1.
Timing run(const Mesh& mesh, int interval, int kind, CouplingParams::Acceleration acceleration, double mu,
           AugmentedSolve solve = AugmentedSolve::bordered) {
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  FluidParams fp;
  fp.linear_solver.refactorisation_interval = interval;
  fp.linear_solver.refactorise_above_iterations = refactorise_above_iterations;
  if (kind != 0) fp.linear_solver.refactorisation_cost = refactorisation_cost;
  fp.time_scheme = time_scheme;
  fp.supg_time_scale = time_scheme == TimeScheme::euler;
  FluidSolver fluid(mesh, fp, channel_boundaries(bc));
  RigidLeafletParams lp;
  lp.block_deg = 45;
  lp.time_scheme = time_scheme;
  RigidLeaflet leaflet(lp);
  FsiParams params;
  params.scheme = kind >= 2 ? CouplingScheme::geometry_explicit : CouplingScheme::implicit;
  params.joint_velocity_solve = kind != 3;
  params.coupling.acceleration = acceleration;
  params.coupling.constant_relaxation = mu;
  params.coupling.max_iterations = 200;
  params.augmented_solve = solve;
  FsiSolver fsi(fluid, leaflet, params);
  std::vector<double> times;
  Timing t;
  const double dt = 1e-3;
  ConstrainedSolverCounts before;
  SolverCounts fluid_before;
  for (int n = 1; n <= last_step; ++n) {
    if (n == first_step && kind != 0) before = fsi.linear_solver_counts();
    if (n == first_step && kind == 0) fluid_before = fluid.solver_counts();
    const auto start = Clock::now();
    int iterations = 1;
    if (kind == 0)
      fluid.step(n * dt, dt);
    else
      iterations = fsi.step(n * dt, dt).coupling_iterations;
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (n >= first_step) {
      times.push_back(seconds);
      t.mean_iterations += iterations / double(last_step - first_step + 1);
      t.max_iterations = std::max(t.max_iterations, iterations);
    }
  }
  // Mean over the steps (refactorisation steps included) is the honest cost per step.
  double mean = 0;
  for (double s : times) mean += s / times.size();
  t.mean_ms = 1e3 * mean;
  const double steps = last_step - first_step + 1;
  if (kind == 0) {
    const SolverCounts& c = fluid.solver_counts();
    t.krylov_per_solve = double(c.krylov_iterations - fluid_before.krylov_iterations) /
                         std::max(1L, c.krylov_solves - fluid_before.krylov_solves);
    t.solves_per_step = double(c.krylov_solves - fluid_before.krylov_solves + c.direct_solves - fluid_before.direct_solves) / steps;
    t.factorisations = double(c.factorisations - fluid_before.factorisations);
  } else {
    const ConstrainedSolverCounts& c = fsi.linear_solver_counts();
    t.solves_per_step =
        double(c.krylov_solves - before.krylov_solves + c.direct_solves - before.direct_solves) / steps;
    t.krylov_per_solve = double(c.krylov_iterations - before.krylov_iterations) /
                         std::max(1L, c.krylov_solves - before.krylov_solves);
    t.factorisations = double(c.factorisations - before.factorisations);
    t.column_solves_per_step = double(c.column_solves - before.column_solves) / steps;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 32;
  const int interval = argc > 2 ? std::atoi(argv[2]) : 10;
  ChannelMeshParams mp;
  mp.h = 1.0 / n;
  const double r = argc > 5 ? std::atof(argv[5]) : 1.0;
  if (r > 1.0) mp.leaflet_region = LeafletRegion{.hinge = Point(2.0, 1.0), .length = 0.8, .refinement = r};
  const Mesh mesh = make_half_channel(mp);
  if (argc > 4 && std::string(argv[4]) == "cycle") first_step = 1, last_step = 800;
  if (argc > 4 && std::string(argv[4]) == "short") last_step = 60;
  if (argc > 6 && std::string(argv[6]) == "bdf2") time_scheme = TimeScheme::bdf2;
  if (argc > 7) refactorise_above_iterations = std::atoi(argv[7]);
  if (argc > 8) refactorisation_cost = std::atof(argv[8]);
  std::printf("h = 1/%d%s (%d vertices), refactorisation interval %d%s, steps %d..%d, %s, mean per step\n", n,
              r > 1.0 ? (", Gmsh, cells h/" + std::to_string(r) + " in the sweep").c_str() : "", mesh.num_vertices(),
              interval,
              refactorise_above_iterations > 0
                  ? (" (bordered: the most, refactorised by need above " + std::to_string(refactorise_above_iterations) +
                     " GMRES iterations per solve)").c_str()
                  : "",
              first_step, last_step, time_scheme == TimeScheme::bdf2 ? "BDF2, steady SUPG tau" : "Euler, transient SUPG tau");
  if (refactorisation_cost > 0)
    std::printf("the augmented LU refactorised by cost: a factorisation worth %g GMRES iterations\n", refactorisation_cost);
  std::printf("| variant | step [ms] | / fluid-only | coupling iterations (mean, max) | solves per step | GMRES per solve | factorisations | sparse column solves per step |\n|---|---|---|---|---|---|---|---|\n");
  const Timing fluid = run(mesh, interval, 0, CouplingParams::Acceleration::aitken, 0);
  const Timing direct = run(mesh, 1, 0, CouplingParams::Acceleration::aitken, 0);
  const auto row = [&](const char* name, const Timing& t) {
    std::printf("| %s | %.2f | %.2f | %.2f, %d | %.2f | %.2f | %.0f | %.1f |\n", name, t.mean_ms, t.mean_ms / fluid.mean_ms,
                t.mean_iterations, t.max_iterations, t.solves_per_step, t.krylov_per_solve, t.factorisations,
                t.column_solves_per_step);
    std::fflush(stdout);
  };
  row("fluid only", fluid);
  row("fluid only, fresh LU every step", direct);
  const auto aitken = CouplingParams::Acceleration::aitken;
  const std::string only = argc > 3 ? argv[3] : "";
  const bool all = only == "all";
  if (only == "adaptive") {  // the three solves head to head, geometry-explicit
    row("bordered, geometry-explicit", run(mesh, interval, 2, aitken, 0));
    row("monolithic, geometry-explicit", run(mesh, interval, 2, aitken, 0, AugmentedSolve::monolithic));
    row("adaptive, geometry-explicit", run(mesh, interval, 2, aitken, 0, AugmentedSolve::adaptive));
    row("adaptive, implicit, Aitken", run(mesh, interval, 1, aitken, 0, AugmentedSolve::adaptive));
    return 0;
  }
  if (only != "monolithic") {
    row("bordered, geometry-explicit", run(mesh, interval, 2, aitken, 0));
    row("bordered, geometry-explicit, two solves", run(mesh, interval, 3, aitken, 0));
    row("bordered, implicit, Aitken", run(mesh, interval, 1, aitken, 0));
  }
  if (only != "bordered") {
    row("monolithic, geometry-explicit", run(mesh, interval, 2, aitken, 0, AugmentedSolve::monolithic));
    row("monolithic, implicit, Aitken", run(mesh, interval, 1, aitken, 0, AugmentedSolve::monolithic));
  }
  if (only != "bordered" && only != "monolithic") {
    row("adaptive, geometry-explicit", run(mesh, interval, 2, aitken, 0, AugmentedSolve::adaptive));
    row("adaptive, implicit, Aitken", run(mesh, interval, 1, aitken, 0, AugmentedSolve::adaptive));
  }
  if (all) row("bordered, implicit, constant 1.0", run(mesh, interval, 1, CouplingParams::Acceleration::constant, 1.0));
  return 0;
}
