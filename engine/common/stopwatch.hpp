#pragma once
// Wall time for the phase timers (never part of a file that must reproduce).
#include <chrono>

namespace engine {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace engine
