#pragma once
// The time loop of a fluid-only run: t_n = t0 + n dt (no accumulated drift), every step handed
// to observers (series, snapshots, progress), which own all output.
#include <vector>

#include "engine/common/errors.hpp"
#include "engine/fluid/fluid_solver.hpp"

namespace engine {

struct TimeGrid {
  double t0 = 0.0;
  double dt = 1e-3;  // [s]
  long steps = 0;
  double time(long n) const { return t0 + static_cast<double>(n) * dt; }
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // Called after step n (n = 1..steps) is accepted; solver.time() == grid.time(n).
  virtual void on_step(const FluidSolver& solver, long n) = 0;
  // Called once after the last step (also when a step throws, before the exception propagates).
  virtual void on_finish(const FluidSolver& /*solver*/, bool /*completed*/) {}
};

// The step indices nearest to the requested snapshot times, sorted and unique. Throws
// InvalidInput for a time outside [t0, t0 + steps dt].
std::vector<long> snapshot_steps(const TimeGrid& grid, const std::vector<double>& times);

// Steps the solver over steps first_step..grid.steps (t_n = grid.time(n)). first_step = 1: a
// fresh run from grid.t0; first_step = k + 1: a run restarted from the checkpoint of step k
// (engine/run/checkpoint.hpp), the solver's time must then be exactly grid.time(k). Throws
// InvalidInput for a bad grid or first step, and what the solver throws.
void run_time_loop(FluidSolver& solver, const TimeGrid& grid, const std::vector<StepObserver*>& observers,
                   long first_step = 1);

// The one time loop of fluid-only and valve runs (run_time_loop, run_valve): steps n =
// first_step..grid.steps, each followed by every observer's on_step(solver, n); on_finish(solver,
// completed) once at the end, also when a step or an observer throws (then completed = false and
// the exception propagates). `time` is the solver's current time, checked on a restart.
template <class Solver, class Observer>
void run_steps(Solver& solver, double time, const TimeGrid& grid, const std::vector<Observer*>& observers,
               long first_step) {
  require(grid.dt > 0.0, "time.dt", grid.dt, "time step must be positive");
  require(grid.steps >= 0, "time.steps", static_cast<double>(grid.steps), "must be non-negative");
  require(first_step >= 1 && first_step <= grid.steps + 1, "first step", static_cast<double>(first_step),
          "must lie in [1, time.steps + 1 = " + std::to_string(grid.steps + 1) + "]");
  if (first_step > 1 && time != grid.time(first_step - 1))
    throw InvalidInput("solver time at restart", to_text(time),
                       "expected grid.time(" + std::to_string(first_step - 1) + ") = " +
                           to_text(grid.time(first_step - 1)) + " (restored from another grid?)");
  try {
    for (long n = first_step; n <= grid.steps; ++n) {
      solver.step(grid.time(n), grid.dt);
      for (auto* o : observers) o->on_step(solver, n);
    }
  } catch (...) {
    for (auto* o : observers) o->on_finish(solver, false);
    throw;
  }
  for (auto* o : observers) o->on_finish(solver, true);
}

}  // namespace engine
