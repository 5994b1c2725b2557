#pragma once
// The time loop of a fluid-only run: t_n = t0 + n dt (no accumulated drift), every step handed
// to observers (series, snapshots, progress), which own all output.
#include <vector>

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

// Steps the solver from grid.t0 over grid.steps steps. Throws what the solver throws.
void run_time_loop(FluidSolver& solver, const TimeGrid& grid, const std::vector<StepObserver*>& observers);

}  // namespace engine
