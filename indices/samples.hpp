#pragma once
// The plain data the indices work on (SPEC §4): a section profile at one time and a waveform. No
// solver type crosses into this library; the study fills these from the engine's probe samples.
//
// Half and full channel. The engine samples the HALF channel (axis at y = 0, wall at y = h). Every
// index is computed planar on the FULL channel (width 2h, Q = 2 x the half-channel flow rate),
// because Gorlin's area is proportional to Q and half and full must never mix. A profile therefore
// carries its extent; the section functions accept only full-channel profiles, and
// `to_full_channel` is the one explicit mirroring.
#include <vector>

namespace indices {

enum class ChannelExtent {
  half,  // y on [0, y_high]: y.front() is the symmetry axis y = 0
  full,  // y on [y_low, y_high]: the whole section
};

// One section x = const at one time, in CGS: y [cm], u_x [cm/s], p [dyn/cm^2]. Samples strictly
// increasing in y, uniformly spaced or not; values are linear between samples.
struct SectionProfile {
  std::vector<double> y, ux, p;
  ChannelExtent extent = ChannelExtent::full;
};

// A scalar against time: t [s] strictly increasing, values in the unit of the quantity (stated by
// whoever builds it). Linear between samples.
struct Waveform {
  std::vector<double> t, values;
};

// A closed time interval [start, end] [s].
struct TimeInterval {
  double start = 0.0, end = 0.0;
  double duration() const { return end - start; }
};

// The temporal mean and the maximum of a quantity over ejection, in the quantity's unit.
struct MeanAndPeak {
  double mean = 0.0, peak = 0.0;
};

// Mirror a half-channel profile about the axis y = 0: y -> -y, u_x and p even. The result has
// 2n - 1 samples on [-y_high, y_high] and extent full. Throws std::invalid_argument when the
// profile is not half, is malformed (see section_quantities.hpp), or y.front() is not 0.
SectionProfile to_full_channel(const SectionProfile& half_profile);

// Q_full = 2 Q_half [cm^2/s]: for a half-channel flow rate taken elsewhere (e.g. the engine's exact
// section integral), the only other place the factor 2 appears.
constexpr double full_channel_flow_rate(double half_channel_flow_rate) { return 2.0 * half_channel_flow_rate; }

}  // namespace indices
