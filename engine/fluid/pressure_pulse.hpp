#pragma once
// The paper's inlet pressure (SPEC §1): periodic with period t4; +p0 on [0, t1), linear to -p0 on
// [t1, t2), -p0 on [t2, t3), linear back to +p0 on [t3, t4).
#include <cmath>

#include "engine/common/errors.hpp"

namespace engine {

struct PaperPulse {
  double p0 = 500.0;  // [dyn/cm^2]
  double t1 = 0.3, t2 = 0.4, t3 = 0.7, t4 = 0.8;  // [s]

  void validate() const {
    require(t1 > 0.0, "pulse.t1", t1, "must be positive");
    require(t2 > t1, "pulse.t2", t2, "must exceed pulse.t1");
    require(t3 >= t2, "pulse.t3", t3, "must not be below pulse.t2");
    require(t4 > t3, "pulse.t4", t4, "must exceed pulse.t3");
  }

  double operator()(double t) const {
    const double tau = t - t4 * std::floor(t / t4);
    if (tau < t1) return p0;
    if (tau < t2) return p0 - 2.0 * p0 * (tau - t1) / (t2 - t1);
    if (tau < t3) return -p0;
    return -p0 + 2.0 * p0 * (tau - t3) / (t4 - t3);
  }
};

}  // namespace engine
