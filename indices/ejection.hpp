#pragma once
// Ejection and time statistics over it (SPEC §4): ejection = the part of a cycle where the valve
// flow rate is positive; "mean" = temporal mean over ejection, "peak" = maximum over ejection;
// use the last simulated cycle. Waveforms are linear between samples; integrals are the trapezoid
// rule on the samples, with the interval ends (the zero crossings of Q) inserted by interpolation.
#include <vector>

#include "indices/samples.hpp"

namespace indices {

// The intervals where Q(t) > 0 (linear interpolant), in time order, ends at the zero crossings.
// May be empty (no forward flow) or hold several intervals (flicker, or several cycles).
struct Ejection {
  std::vector<TimeInterval> intervals;
  double duration() const;  // sum of the interval durations [s]
  bool empty() const { return intervals.empty(); }
};

// Checks a waveform: >= 2 samples, t and values of one size, t strictly increasing, finite values.
// `name` is used in the message. Throws std::invalid_argument.
void validate_waveform(const Waveform& waveform, const char* name);

// Ejection of a valve flow-rate waveform: {t : Q(t) > 0} as intervals [s].
Ejection find_ejection(const Waveform& flow_rate);

// w(t) by linear interpolation [unit of w]; throws when t is outside [t_0, t_N].
double value_at(const Waveform& waveform, double t);

// The last complete cycle [t_0 + (k-1) T, t_0 + k T], k = floor((t_N - t_0)/T) (to 1e-6 T) [s];
// throws when the waveform spans less than one period.
TimeInterval last_cycle(const Waveform& waveform, double period, double cycle_start = 0.0);

// The part of w on [interval.start, interval.end], ends interpolated (inside the samples' span).
Waveform restrict_to(const Waveform& waveform, const TimeInterval& interval);

// int_ej w dt, trapezoid [unit of w * s].
double ejection_integral(const Waveform& waveform, const Ejection& ejection);

// (1 / T_ej) int_ej w dt [unit of w]; throws for an empty ejection.
double ejection_mean(const Waveform& waveform, const Ejection& ejection);

// max_ej w(t) over the samples inside ejection and the interpolated interval ends [unit of w];
// throws for an empty ejection.
double ejection_peak(const Waveform& waveform, const Ejection& ejection);

// {ejection_mean, ejection_peak} [unit of w].
MeanAndPeak ejection_mean_and_peak(const Waveform& waveform, const Ejection& ejection);

// Flow-weighted mean int_ej w Q dt / int_ej Q dt [unit of w]; w and Q on the same time samples.
double flow_weighted_mean(const Waveform& waveform, const Waveform& flow_rate, const Ejection& ejection);

// The sample-by-sample combination a - b (same t) [unit of a].
Waveform difference(const Waveform& a, const Waveform& b);

}  // namespace indices
