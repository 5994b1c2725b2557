// Whole FSI steps with the two solves of the augmented (u, p, e, λ) system
// (engine/immersed/constrained_solver.hpp): the bordered and the monolithic one give the same
// motion; the monolithic path reuses its factorisation while the leaflet rests on a stop. The
// solver-level comparison: tests/unit/immersed/test_bordered_preconditioner.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/structure/rigid_leaflet.hpp"

namespace {

using namespace engine;

ChannelMeshParams coarse_channel() {
  ChannelMeshParams p;
  p.h = 1.0 / 16;
  return p;
}

// Whole FSI steps: the bordered, the monolithic and the adaptive solves give the same motion
// (GMRES tolerance 1e-12 on each solve; the coupling tolerance is far coarser, so 1e-7 degree is
// room enough while a wrong border would move the leaflet by degrees). The monolithic path
// factorises only in the steps where the leaflet moved and on the fluid's schedule: once it has
// rested a whole step on the 45° stop (the step that reached the stop factorised at the first
// coupling iterate, before the clamp), it reuses the factorisation. The adaptive one solves
// monolithic at rest (and reuses its factorisation there too) and bordered while the leaflet
// moves, so it never factorises for motion: its factorisations are the fluid's schedule plus one
// per switch between the two.
TEST(AugmentedSolves, FsiStepsAgreeAndRestingStepsReuseTheFactorisation) {
  const Mesh mesh = make_half_channel(coarse_channel());
  struct Run {
    std::vector<double> theta;
    long factorisations_at_rest = 0, factorisations = 0, monolithic_prepares = 0;
    long factorisations_at_rest_on_monolithic = 0;  // in resting steps after a monolithic step
    int rest_steps = 0, switches = 0, scheduled = 0;
  };
  auto run = [&](AugmentedSolve solve) {
    Run r;
    ChannelBoundaryOptions bc;
    bc.inlet_pressure = PaperPulse{};
    FluidSolver fluid(mesh, FluidParams{}, channel_boundaries(bc));
    RigidLeafletParams lp;
    lp.block_deg = 45;
    RigidLeaflet leaflet(lp);
    FsiParams fp;
    fp.augmented_solve = solve;
    FsiSolver fsi(fluid, leaflet, fp);
    bool rested = false;  // the previous step began and ended at rest
    bool was_monolithic = false;
    for (int n = 1; n <= 300; ++n) {
      const bool at_rest = n > 1 && leaflet.state().velocities[0] == 0.0;
      const ConstrainedSolverCounts before = fsi.linear_solver_counts();
      fsi.step(n * 1e-3, 1e-3);
      const ConstrainedSolverCounts& after = fsi.linear_solver_counts();
      const bool rests = at_rest && leaflet.state().velocities[0] == 0.0;
      if (rests && rested && !fluid.refactorises_at(n)) {
        ++r.rest_steps;
        r.factorisations_at_rest += after.factorisations - before.factorisations;
        if (was_monolithic) r.factorisations_at_rest_on_monolithic += after.factorisations - before.factorisations;
      }
      const bool monolithic_now = after.monolithic_prepares > before.monolithic_prepares;
      r.switches += n > 1 && monolithic_now != was_monolithic;
      r.scheduled += fluid.refactorises_at(n);
      was_monolithic = monolithic_now;
      rested = rests;
      r.theta.push_back(leaflet.state().positions[0] * 180.0 / std::numbers::pi);
    }
    r.factorisations = fsi.linear_solver_counts().factorisations;
    r.monolithic_prepares = fsi.linear_solver_counts().monolithic_prepares;
    return r;
  };
  const Run monolithic = run(AugmentedSolve::monolithic);
  const Run bordered = run(AugmentedSolve::bordered);
  const Run adaptive = run(AugmentedSolve::adaptive);
  double worst = 0, worst_adaptive = 0;
  for (std::size_t i = 0; i < bordered.theta.size(); ++i) {
    worst = std::max(worst, std::abs(bordered.theta[i] - monolithic.theta[i]));
    worst_adaptive = std::max(worst_adaptive, std::abs(adaptive.theta[i] - monolithic.theta[i]));
  }
  std::printf("factorisations in 300 steps: monolithic %ld, bordered %ld, adaptive %ld (%ld monolithic prepares, "
              "%d switches, %d scheduled)\n",
              monolithic.factorisations, bordered.factorisations, adaptive.factorisations,
              adaptive.monolithic_prepares, adaptive.switches, adaptive.scheduled);
  EXPECT_LT(worst, 1e-7);
  EXPECT_LT(worst_adaptive, 1e-7);
  EXPECT_NEAR(monolithic.theta.back(), 45.0, 1e-9);  // the run reaches the stop and rests there
  EXPECT_GT(monolithic.rest_steps, 50);
  EXPECT_EQ(monolithic.factorisations_at_rest, 0);
  EXPECT_EQ(adaptive.rest_steps, monolithic.rest_steps);
  // At rest it factorises only when it switches to the monolithic solve (the first resting step).
  EXPECT_LE(adaptive.factorisations_at_rest, adaptive.switches);
  EXPECT_EQ(adaptive.factorisations_at_rest_on_monolithic, 0);
  EXPECT_GE(adaptive.monolithic_prepares, adaptive.rest_steps);  // every resting step solved monolithic
  EXPECT_GT(adaptive.switches, 0);
  EXPECT_LE(adaptive.factorisations, adaptive.scheduled + adaptive.switches);  // none for motion
  EXPECT_EQ(bordered.monolithic_prepares, 0);
  EXPECT_EQ(monolithic.monolithic_prepares, 0);  // the count is the adaptive choice's
}

// Refactorisation by need (LinearSolverParams::refactorise_above_iterations, the bordered and the
// adaptive solve): a step factorises exactly when the previous step's GMRES took more than the
// threshold per solve, when the factorisation has served `refactorisation_interval` steps, on the
// first step, or (adaptive) when it switches between its bordered and monolithic solves; and the
// motion is the step schedule's (GMRES tolerance 1e-12 on each solve, as above).
TEST(AugmentedSolves, RefactorisationByNeedFollowsTheGmresCountAndKeepsTheMotion) {
  const Mesh mesh = make_half_channel(coarse_channel());
  struct Step {
    bool factorised, monolithic;
    double iterations_per_solve;
  };
  auto run = [&](AugmentedSolve solve, int interval, int threshold, std::vector<double>& theta, std::vector<Step>& steps) {
    ChannelBoundaryOptions bc;
    bc.inlet_pressure = PaperPulse{};
    FluidParams params;
    params.linear_solver.refactorisation_interval = interval;
    params.linear_solver.refactorise_above_iterations = threshold;
    FluidSolver fluid(mesh, params, channel_boundaries(bc));
    RigidLeafletParams lp;
    lp.block_deg = 45;
    RigidLeaflet leaflet(lp);
    FsiParams fp;
    fp.augmented_solve = solve;
    fp.scheme = CouplingScheme::geometry_explicit;
    FsiSolver fsi(fluid, leaflet, fp);
    for (int n = 1; n <= 300; ++n) {
      const ConstrainedSolverCounts before = fsi.linear_solver_counts();
      fsi.step(n * 1e-3, 1e-3);
      const ConstrainedSolverCounts& after = fsi.linear_solver_counts();
      const long solves = after.krylov_solves - before.krylov_solves;
      steps.push_back({after.factorisations > before.factorisations, after.monolithic_prepares > before.monolithic_prepares,
                       solves > 0 ? double(after.krylov_iterations - before.krylov_iterations) / double(solves) : 0.0});
      theta.push_back(leaflet.state().positions[0] * 180.0 / std::numbers::pi);
    }
  };
  for (const AugmentedSolve solve : {AugmentedSolve::bordered, AugmentedSolve::adaptive}) {
    const char* name = solve == AugmentedSolve::bordered ? "bordered" : "adaptive";
    std::vector<double> scheduled, by_need;
    std::vector<Step> scheduled_steps, steps;
    run(solve, 10, 0, scheduled, scheduled_steps);
    const int interval = 40, threshold = 6;
    run(solve, interval, threshold, by_need, steps);
    double worst = 0;
    for (std::size_t i = 0; i < scheduled.size(); ++i) worst = std::max(worst, std::abs(scheduled[i] - by_need[i]));
    EXPECT_LT(worst, 1e-7) << name;
    int age = 0, factorisations = 0, for_need = 0, for_age = 0, switches = 0;
    for (std::size_t n = 0; n < steps.size(); ++n) {
      const bool needed = n > 0 && steps[n - 1].iterations_per_solve > threshold;
      const bool aged = age >= interval;
      const bool switched = n > 0 && steps[n].monolithic != steps[n - 1].monolithic;
      EXPECT_EQ(steps[n].factorised, n == 0 || needed || aged || switched) << name << ", step " << n + 1 << ", age " << age;
      for_need += n > 0 && needed;
      for_age += n > 0 && aged && !needed;
      switches += switched;
      factorisations += steps[n].factorised;
      age = steps[n].factorised ? 1 : age + 1;
    }
    int scheduled_factorisations = 0;
    for (const Step& step : scheduled_steps) scheduled_factorisations += step.factorised;
    std::printf("%s, by need (threshold %d, at most %d steps): %d factorisations in 300 steps (%d by need, %d by age, "
                "%d switches); the schedule of 10: %d\n",
                name, threshold, interval, factorisations, for_need, for_age, switches, scheduled_factorisations);
    EXPECT_GT(for_need, 0) << name << ": the threshold never acted";
    EXPECT_EQ(switches > 0, solve == AugmentedSolve::adaptive) << name;
  }
}

// Refactorisation by cost (LinearSolverParams::refactorisation_cost F) under a protocol's time
// defaults (BDF2 and the steady τ, whose GMRES count grows with the LU's age). The adaptive solve:
// a step after a monolithic one (the leaflet at rest) factorises exactly when the previous step's
// GMRES iterations times the steps on the factorisation reached F plus the iterations of those
// steps (a step that factorised counts none), or the factorisation served
// `refactorisation_interval` steps, or the by-need threshold (when set) acts, or the solve
// switches; a step after a bordered one (moving) keeps its rule: the step schedule, or by need.
// Four settings: the default F = 15 over the opening, the rest on the stop and the start of the
// closing; the interval 3 with an F too large to act (the age decides); F with the threshold 9;
// GMRES capped at 11 iterations, so that a resting step falls back to a factorisation (a
// fallback factorises in its step, and its failed iterations are not charged to the new LU).
// The engine's monolithic solve with F: the steps in which the leaflet moved factorise as without
// it. The motion is the schedule's in every run (GMRES tolerance 1e-12, as above), and the
// resting steps take fewer GMRES iterations.
TEST(AugmentedSolves, RefactorisationByCostAtRestFollowsTheMeanCostAndKeepsTheMotion) {
  const Mesh mesh = make_half_channel(coarse_channel());
  struct Step {
    bool factorised, monolithic, fell_back;
    long iterations, solves;
  };
  struct Setting {
    AugmentedSolve solve;
    double cost;
    int interval, threshold, steps;
    int max_krylov_iterations = 30;
  };
  auto run = [&](const Setting& setting, std::vector<double>& theta, std::vector<Step>& steps) {
    ChannelBoundaryOptions bc;
    bc.inlet_pressure = PaperPulse{};
    FluidParams params;
    params.time_scheme = TimeScheme::bdf2;
    params.supg_time_scale = false;
    params.linear_solver.refactorisation_interval = setting.interval;
    params.linear_solver.refactorisation_cost = setting.cost;
    params.linear_solver.refactorise_above_iterations = setting.threshold;
    params.linear_solver.max_krylov_iterations = setting.max_krylov_iterations;
    FluidSolver fluid(mesh, params, channel_boundaries(bc));
    RigidLeafletParams lp;
    lp.block_deg = 45;
    lp.time_scheme = TimeScheme::bdf2;
    RigidLeaflet leaflet(lp);
    FsiParams fp;
    fp.augmented_solve = setting.solve;
    fp.scheme = CouplingScheme::geometry_explicit;
    FsiSolver fsi(fluid, leaflet, fp);
    for (int n = 1; n <= setting.steps; ++n) {
      const ConstrainedSolverCounts before = fsi.linear_solver_counts();
      fsi.step(n * 1e-3, 1e-3);
      const ConstrainedSolverCounts& after = fsi.linear_solver_counts();
      steps.push_back({after.factorisations > before.factorisations, after.monolithic_prepares > before.monolithic_prepares,
                       after.krylov_fallbacks > before.krylov_fallbacks, after.krylov_iterations - before.krylov_iterations,
                       after.krylov_solves - before.krylov_solves});
      theta.push_back(leaflet.state().positions[0] * 180.0 / std::numbers::pi);
    }
  };
  const auto worst_gap = [](const std::vector<double>& a, const std::vector<double>& b) {
    double worst = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
  };
  const auto resting_iterations = [](const std::vector<Step>& steps, const std::vector<double>& theta) {
    long sum = 0;
    for (std::size_t n = 2; n < steps.size(); ++n) sum += theta[n] == theta[n - 1] && theta[n - 1] == theta[n - 2] ? steps[n].iterations : 0;
    return sum;
  };
  std::vector<double> scheduled;
  std::vector<Step> scheduled_steps;
  run({AugmentedSolve::adaptive, 0, 10, 0, 480}, scheduled, scheduled_steps);
  for (const Setting& setting :
       {Setting{AugmentedSolve::adaptive, 15, 10, 0, 480}, Setting{AugmentedSolve::adaptive, 1e6, 3, 0, 300},
        Setting{AugmentedSolve::adaptive, 15, 10, 9, 300}, Setting{AugmentedSolve::adaptive, 15, 40, 0, 300, 11}}) {
    std::vector<double> theta;
    std::vector<Step> steps;
    run(setting, theta, steps);
    const std::string name = "F " + std::to_string(setting.cost) + ", interval " + std::to_string(setting.interval) +
                             ", threshold " + std::to_string(setting.threshold) + ", GMRES at most " +
                             std::to_string(setting.max_krylov_iterations);
    EXPECT_LT(worst_gap(scheduled, theta), 1e-7) << name;
    long age = 0, iterations = 0, for_cost = 0, for_age = 0, for_need = 0, to_motion = 0, factorising_iterations = 0;
    for (std::size_t n = 0; n < steps.size(); ++n) {
      const bool switched = n > 0 && steps[n].monolithic != steps[n - 1].monolithic;
      bool expected = n == 0 || switched || steps[n].fell_back;  // a fallback factorises in the step
      if (n > 0) {
        const Step& last = steps[n - 1];
        const bool aged = age >= setting.interval;
        const bool needed = setting.threshold > 0 && last.solves > 0 &&
                            double(last.iterations) / double(last.solves) > setting.threshold;
        if (last.monolithic) {
          const bool dearer = double((last.factorised ? 0 : last.iterations) * age) >= setting.cost + double(iterations);
          expected = expected || dearer || aged || needed;
          for_cost += dearer && !switched;
          for_age += aged && !dearer && !needed && !switched;
        } else if (setting.threshold > 0) {
          expected = expected || needed || aged;
        } else {
          expected = expected || n % setting.interval == 0;  // step n + 1 on the schedule of steps 1, 11, 21, ...
        }
        for_need += needed && !switched;
        to_motion += last.monolithic && !steps[n].monolithic;
      }
      EXPECT_EQ(steps[n].factorised, expected) << name << ", step " << n + 1 << ", age " << age << ", iterations " << iterations;
      age = steps[n].factorised ? 1 : age + 1;
      iterations = steps[n].factorised ? 0 : iterations + steps[n].iterations;
      factorising_iterations += steps[n].factorised && steps[n].monolithic ? steps[n].iterations : 0;
    }
    const long at_rest = resting_iterations(steps, theta);
    const long at_rest_scheduled =
        resting_iterations(std::vector<Step>(scheduled_steps.begin(), scheduled_steps.begin() + setting.steps),
                           std::vector<double>(scheduled.begin(), scheduled.begin() + setting.steps));
    std::printf("%s: %ld factorisations for the cost, %ld for the age, %ld by need, %ld returns to motion; GMRES "
                "iterations at rest %ld (the schedule of 10: %ld over the same steps), %ld in factorising resting steps\n",
                name.c_str(), for_cost, for_age, for_need, to_motion, at_rest, at_rest_scheduled, factorising_iterations);
    EXPECT_LT(at_rest, at_rest_scheduled) << name;
    if (setting.cost < 1e3) { EXPECT_GT(for_cost, 0) << name << ": the cost never acted"; }
    if (setting.cost > 1e3) { EXPECT_GT(for_age, 0) << name << ": the age never acted"; }
    if (setting.threshold > 0) { EXPECT_GT(for_need, 0) << name << ": the threshold never acted"; }
    if (setting.steps == 480) { EXPECT_GT(to_motion, 0) << name << ": the leaflet never left the stop"; }
    // With GMRES capped, a resting step's failed attempt falls back to a factorisation: its
    // iterations are the ones a factorising step must not charge to the new LU.
    if (setting.max_krylov_iterations < 30) { EXPECT_GT(factorising_iterations, 0) << name << ": no fallback at rest"; }
  }
  // The engine's monolithic solve (factorised for every step in which the leaflet moved).
  std::vector<double> plain, by_cost;
  std::vector<Step> plain_steps, cost_steps;
  run({AugmentedSolve::monolithic, 0, 10, 0, 300}, plain, plain_steps);
  run({AugmentedSolve::monolithic, 15, 10, 0, 300}, by_cost, cost_steps);
  EXPECT_LT(worst_gap(plain, by_cost), 1e-7);
  int moving = 0;
  for (std::size_t n = 1; n < cost_steps.size(); ++n)
    if (by_cost[n] != by_cost[n - 1]) {
      ++moving;
      EXPECT_EQ(cost_steps[n].factorised, plain_steps[n].factorised) << "monolithic, step " << n + 1;
    }
  EXPECT_GT(moving, 100);
  EXPECT_LT(resting_iterations(cost_steps, by_cost), resting_iterations(plain_steps, plain));
}

}  // namespace
