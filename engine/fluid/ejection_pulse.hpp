#pragma once
// A flow-rate waveform for flow-driven runs (cases compared at equal flow, the way clinicians
// grade): periodic with period T; a half-sine ejection of volume V_ej over [0, t_ej), a half-sine
// closing backflow of volume V_c over [t_ej, t_ej + t_c), no flow after. Q(t) in volume per
// second of whatever the volumes are (the caller chooses full or half channel).
#include <cmath>
#include <numbers>

#include "engine/common/errors.hpp"

namespace engine {

struct EjectionPulse {
  double ejected_volume = 10.0;  // V_ej
  double ejection_time = 0.4;    // t_ej [s]
  double closing_volume = 0.5;   // V_c (flows back)
  double closing_time = 0.05;    // t_c [s]
  double period = 0.8;           // T [s]

  void validate() const {
    require(ejected_volume > 0.0 && std::isfinite(ejected_volume), "pulse.ejected_volume", ejected_volume, "must be positive");
    require(ejection_time > 0.0, "pulse.ejection_time", ejection_time, "must be positive");
    require(closing_volume >= 0.0 && std::isfinite(closing_volume), "pulse.closing_volume", closing_volume,
            "must be non-negative");
    require(closing_time > 0.0, "pulse.closing_time", closing_time, "must be positive");
    require(ejection_time + closing_time <= period, "pulse.period", period,
            "must hold the ejection and the closing backflow");
  }

  double operator()(double t) const {
    const double tau = t - period * std::floor(t / period);
    const double pi = std::numbers::pi;
    if (tau < ejection_time) return 0.5 * pi * ejected_volume / ejection_time * std::sin(pi * tau / ejection_time);
    const double s = tau - ejection_time;
    if (s < closing_time) return -0.5 * pi * closing_volume / closing_time * std::sin(pi * s / closing_time);
    return 0.0;
  }
};

}  // namespace engine
