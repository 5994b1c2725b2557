#include "engine/run/time_loop.hpp"

#include <algorithm>
#include <cmath>

#include "engine/common/errors.hpp"

namespace engine {

void validate(const TimeGrid& grid) {
  require(grid.dt > 0.0 && std::isfinite(grid.dt), "time.dt", grid.dt, "time step must be positive");
  require(grid.steps >= 0, "time.steps", static_cast<double>(grid.steps), "must be non-negative");
}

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

}  // namespace engine
