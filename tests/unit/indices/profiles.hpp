#pragma once
// Analytic section profiles and waveforms for the indices tests (closed forms for every index).
#include <cmath>
#include <functional>
#include <numbers>

#include "indices/samples.hpp"

namespace indices::testing {

// n uniform samples of u(y) on [low, high], pressure p(y) (default 0).
inline SectionProfile sampled_profile(double low, double high, int n, const std::function<double(double)>& u,
                                      ChannelExtent extent = ChannelExtent::full,
                                      const std::function<double(double)>& p = [](double) { return 0.0; }) {
  SectionProfile profile;
  profile.extent = extent;
  for (int i = 0; i < n; ++i) {
    const double y = low + (high - low) * i / (n - 1);
    profile.y.push_back(y);
    profile.ux.push_back(u(y));
    profile.p.push_back(p(y));
  }
  return profile;
}

// n + 1 uniform samples of f(t) on [start, end].
inline Waveform sampled_waveform(double start, double end, int n, const std::function<double(double)>& f) {
  Waveform waveform;
  for (int i = 0; i <= n; ++i) {
    const double t = start + (end - start) * i / n;
    waveform.t.push_back(t);
    waveform.values.push_back(f(t));
  }
  return waveform;
}

}  // namespace indices::testing
