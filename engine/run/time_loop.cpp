#include "engine/run/time_loop.hpp"

#include <algorithm>
#include <cmath>

#include "engine/common/errors.hpp"

namespace engine {

std::vector<long> snapshot_steps(const TimeGrid& grid, const std::vector<double>& times) {
  std::vector<long> steps;
  for (double t : times) {
    const long n = std::lround((t - grid.t0) / grid.dt);
    if (n < 0 || n > grid.steps) throw InvalidInput("snapshot time", to_text(t), "outside the simulated interval");
    steps.push_back(n);
  }
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

void run_time_loop(FluidSolver& solver, const TimeGrid& grid, const std::vector<StepObserver*>& observers,
                   long first_step) {
  run_steps(solver, solver.time(), grid, observers, first_step);
}

}  // namespace engine
