#include "engine/run/time_loop.hpp"

#include "engine/common/errors.hpp"

namespace engine {

void run_time_loop(FluidSolver& solver, const TimeGrid& grid, const std::vector<StepObserver*>& observers) {
  require(grid.dt > 0.0, "time.dt", grid.dt, "time step must be positive");
  require(grid.steps >= 0, "time.steps", static_cast<double>(grid.steps), "must be non-negative");
  try {
    for (long n = 1; n <= grid.steps; ++n) {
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
