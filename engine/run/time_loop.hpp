#pragma once
// The time grid of a run: t_n = t0 + n dt (no accumulated drift) for n = 0..steps.
#include <vector>

namespace engine {

struct TimeGrid {
  double t0 = 0.0;
  double dt = 1e-3;  // [s]
  long steps = 0;
  double time(long n) const { return t0 + static_cast<double>(n) * dt; }
};

// Throws InvalidInput naming time.dt / time.steps for a non-positive step or a negative count.
void validate(const TimeGrid& grid);

// The step indices nearest to the requested snapshot times, sorted and unique. Throws
// InvalidInput for a time outside [t0, t0 + steps dt].
std::vector<long> snapshot_steps(const TimeGrid& grid, const std::vector<double>& times);

}  // namespace engine
