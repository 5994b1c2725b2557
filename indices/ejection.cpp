// Ejection intervals, cycle selection and trapezoid statistics over ejection (SPEC §4).
#include "indices/ejection.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "indices/checks.hpp"

namespace indices {
namespace {

// Index i with t[i] <= time < t[i+1] (the last segment for time = t_N).
std::size_t segment_of(const std::vector<double>& t, double time) {
  const auto upper = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t i = upper == t.begin() ? 0 : static_cast<std::size_t>(upper - t.begin()) - 1;
  return std::min(i, t.size() - 2);
}

double interpolate(const Waveform& w, std::size_t i, double time) {
  const double s = (time - w.t[i]) / (w.t[i + 1] - w.t[i]);
  return (1.0 - s) * w.values[i] + s * w.values[i + 1];
}

void require_inside(const char* function, const Waveform& w, const TimeInterval& interval) {
  const double tolerance = 1e-12 * (w.t.back() - w.t.front());
  if (interval.start < w.t.front() - tolerance) {
    checks::fail(function, "interval.start", interval.start,
                 "before the waveform's first sample t = " + std::to_string(w.t.front()));
  }
  if (interval.end > w.t.back() + tolerance) {
    checks::fail(function, "interval.end", interval.end,
                 "after the waveform's last sample t = " + std::to_string(w.t.back()));
  }
  if (interval.end < interval.start) {
    checks::fail(function, "interval.end", interval.end, "before interval.start = " + std::to_string(interval.start));
  }
}

// Samples of w on [a, b] with interpolated ends (a, b clamped to the span).
Waveform clip(const Waveform& w, double a, double b) {
  a = std::max(a, w.t.front());
  b = std::min(b, w.t.back());
  Waveform part;
  part.t.push_back(a);
  part.values.push_back(interpolate(w, segment_of(w.t, a), a));
  for (std::size_t i = 0; i < w.t.size(); ++i) {
    if (w.t[i] > a && w.t[i] < b) {
      part.t.push_back(w.t[i]);
      part.values.push_back(w.values[i]);
    }
  }
  if (b > a) {
    part.t.push_back(b);
    part.values.push_back(interpolate(w, segment_of(w.t, b), b));
  }
  return part;
}

double trapezoid(const Waveform& w) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < w.t.size(); ++i) sum += 0.5 * (w.values[i] + w.values[i + 1]) * (w.t[i + 1] - w.t[i]);
  return sum;
}

void require_ejection(const char* function, const Ejection& ejection) {
  if (ejection.empty() || !(ejection.duration() > 0.0)) {
    checks::fail(function, "ejection.duration()", ejection.empty() ? 0.0 : ejection.duration(),
                 "no ejection: the flow rate is never positive");
  }
}

void require_same_times(const char* function, const Waveform& a, const char* a_name, const Waveform& b,
                        const char* b_name) {
  checks::require_same_size(function, std::string(b_name) + ".t", b.t.size(), std::string(a_name) + ".t", a.t.size());
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    if (a.t[i] != b.t[i]) {
      checks::fail(function, checks::indexed(std::string(b_name) + ".t", i), b.t[i],
                   "must equal " + checks::indexed(std::string(a_name) + ".t", i) + " = " + std::to_string(a.t[i]));
    }
  }
}

}  // namespace

double Ejection::duration() const {
  double sum = 0.0;
  for (const TimeInterval& interval : intervals) sum += interval.duration();
  return sum;
}

void validate_waveform(const Waveform& waveform, const char* name) {
  const std::string base(name);
  checks::require_size_at_least("waveform", base + ".t", waveform.t.size(), 2);
  checks::require_same_size("waveform", base + ".values", waveform.values.size(), base + ".t", waveform.t.size());
  checks::require_all_finite("waveform", base + ".t", waveform.t);
  checks::require_all_finite("waveform", base + ".values", waveform.values);
  checks::require_increasing("waveform", base + ".t", waveform.t);
}

Ejection find_ejection(const Waveform& flow_rate) {
  validate_waveform(flow_rate, "flow_rate");
  Ejection ejection;
  const auto add = [&ejection](double start, double end) {
    if (!ejection.intervals.empty() && ejection.intervals.back().end == start) {
      ejection.intervals.back().end = end;  // contiguous with the previous piece
    } else {
      ejection.intervals.push_back({start, end});
    }
  };
  const std::vector<double>& t = flow_rate.t;
  const std::vector<double>& q = flow_rate.values;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double dt = t[i + 1] - t[i];
    if (q[i] > 0.0 && q[i + 1] > 0.0) {
      add(t[i], t[i + 1]);
    } else if (q[i] > 0.0) {  // Q falls to <= 0 within the segment
      add(t[i], t[i] + dt * q[i] / (q[i] - q[i + 1]));
    } else if (q[i + 1] > 0.0) {  // Q rises from <= 0 within the segment
      add(t[i] + dt * (-q[i]) / (q[i + 1] - q[i]), t[i + 1]);
    }
  }
  return ejection;
}

double value_at(const Waveform& waveform, double t) {
  validate_waveform(waveform, "waveform");
  require_inside("value_at", waveform, {t, t});
  return interpolate(waveform, segment_of(waveform.t, t), t);
}

TimeInterval last_cycle(const Waveform& waveform, double period, double cycle_start) {
  validate_waveform(waveform, "waveform");
  checks::require_positive("last_cycle", "period", period);
  checks::require_finite("last_cycle", "cycle_start", cycle_start);
  if (cycle_start < waveform.t.front() - 1e-6 * period) {
    checks::fail("last_cycle", "cycle_start", cycle_start,
                 "before the waveform's first sample t = " + std::to_string(waveform.t.front()));
  }
  const double cycles = std::floor((waveform.t.back() - cycle_start) / period + 1e-6);
  if (cycles < 1.0) {
    checks::fail("last_cycle", "period", period,
                 "the waveform spans less than one cycle from cycle_start = " + std::to_string(cycle_start) +
                     " to t = " + std::to_string(waveform.t.back()));
  }
  const double end = std::min(cycle_start + cycles * period, waveform.t.back());
  return {std::max(end - period, waveform.t.front()), end};
}

Waveform restrict_to(const Waveform& waveform, const TimeInterval& interval) {
  validate_waveform(waveform, "waveform");
  require_inside("restrict_to", waveform, interval);
  if (!(interval.duration() > 0.0)) checks::fail("restrict_to", "interval.duration()", interval.duration(), "must be positive");
  return clip(waveform, interval.start, interval.end);
}

double ejection_integral(const Waveform& waveform, const Ejection& ejection) {
  validate_waveform(waveform, "waveform");
  double sum = 0.0;
  for (const TimeInterval& interval : ejection.intervals) {
    require_inside("ejection_integral", waveform, interval);
    sum += trapezoid(clip(waveform, interval.start, interval.end));
  }
  return sum;
}

double ejection_mean(const Waveform& waveform, const Ejection& ejection) {
  require_ejection("ejection_mean", ejection);
  return ejection_integral(waveform, ejection) / ejection.duration();
}

double ejection_peak(const Waveform& waveform, const Ejection& ejection) {
  require_ejection("ejection_peak", ejection);
  validate_waveform(waveform, "waveform");
  double peak = -INFINITY;
  for (const TimeInterval& interval : ejection.intervals) {
    require_inside("ejection_peak", waveform, interval);
    const Waveform part = clip(waveform, interval.start, interval.end);
    peak = std::max(peak, *std::max_element(part.values.begin(), part.values.end()));
  }
  return peak;
}

MeanAndPeak ejection_mean_and_peak(const Waveform& waveform, const Ejection& ejection) {
  return {ejection_mean(waveform, ejection), ejection_peak(waveform, ejection)};
}

double flow_weighted_mean(const Waveform& waveform, const Waveform& flow_rate, const Ejection& ejection) {
  require_ejection("flow_weighted_mean", ejection);
  validate_waveform(waveform, "waveform");
  validate_waveform(flow_rate, "flow_rate");
  require_same_times("flow_weighted_mean", waveform, "waveform", flow_rate, "flow_rate");
  Waveform weighted{waveform.t, waveform.values};
  for (std::size_t i = 0; i < weighted.values.size(); ++i) weighted.values[i] *= flow_rate.values[i];
  const double volume = ejection_integral(flow_rate, ejection);
  if (!(volume > 0.0)) checks::fail("flow_weighted_mean", "ejected volume int_ej Q dt", volume, "must be positive");
  return ejection_integral(weighted, ejection) / volume;
}

Waveform difference(const Waveform& a, const Waveform& b) {
  validate_waveform(a, "a");
  validate_waveform(b, "b");
  require_same_times("difference", a, "a", b, "b");
  Waveform result{a.t, a.values};
  for (std::size_t i = 0; i < result.values.size(); ++i) result.values[i] -= b.values[i];
  return result;
}

}  // namespace indices
