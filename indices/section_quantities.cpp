// Section integrals of a sampled profile (SPEC §4 table): trapezoid rules, with the forward-flow
// part integrated on the samples plus the zero crossings of u_x.
#include "indices/section_quantities.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "indices/checks.hpp"

namespace indices {
namespace {

// int f dy by the trapezoid rule on the samples.
double trapezoid(const std::vector<double>& y, const std::vector<double>& f) {
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) sum += 0.5 * (f[i] + f[i + 1]) * (y[i + 1] - y[i]);
  return sum;
}

// int_{u>0} u dy and int_{u>0} u^2 dy: trapezoid on the samples of max(u, 0) with every sign change
// of the linear interpolant inserted as a sample (value 0), so a segment that crosses zero adds
// the triangle on its positive side only.
struct ForwardIntegrals {
  double velocity = 0.0, velocity_squared = 0.0;
};

ForwardIntegrals forward_integrals(const std::vector<double>& y, const std::vector<double>& u) {
  ForwardIntegrals sums;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) {
    const double u0 = u[i], u1 = u[i + 1], dy = y[i + 1] - y[i];
    if (u0 > 0.0 && u1 > 0.0) {
      sums.velocity += 0.5 * (u0 + u1) * dy;
      sums.velocity_squared += 0.5 * (u0 * u0 + u1 * u1) * dy;
    } else if (u0 > 0.0 || u1 > 0.0) {
      const double positive = std::max(u0, u1);
      const double length = dy * positive / (positive - std::min(u0, u1));  // up to the zero crossing
      sums.velocity += 0.5 * positive * length;
      sums.velocity_squared += 0.5 * positive * positive * length;
    }
  }
  return sums;
}

}  // namespace

void validate_profile(const SectionProfile& profile, bool require_full) {
  constexpr const char* function = "section profile";
  checks::require_size_at_least(function, "profile.y", profile.y.size(), 2);
  checks::require_same_size(function, "profile.ux", profile.ux.size(), "profile.y", profile.y.size());
  checks::require_same_size(function, "profile.p", profile.p.size(), "profile.y", profile.y.size());
  checks::require_all_finite(function, "profile.y", profile.y);
  checks::require_all_finite(function, "profile.ux", profile.ux);
  checks::require_all_finite(function, "profile.p", profile.p);
  checks::require_increasing(function, "profile.y", profile.y);
  if (require_full && profile.extent != ChannelExtent::full) {
    checks::fail(function, "profile.extent (0 = half)", 0.0,
                 "indices are computed on the full channel: mirror the half profile with to_full_channel");
  }
}

SectionProfile to_full_channel(const SectionProfile& half_profile) {
  validate_profile(half_profile, false);
  if (half_profile.extent != ChannelExtent::half) {
    checks::fail("to_full_channel", "half_profile.extent (1 = full)", 1.0, "profile is already full-channel");
  }
  const double span = half_profile.y.back() - half_profile.y.front();
  if (std::abs(half_profile.y.front()) > 1e-12 * span) {
    checks::fail("to_full_channel", "half_profile.y[0]", half_profile.y.front(),
                 "a half-channel profile must start on the axis y = 0");
  }
  const std::size_t n = half_profile.y.size();
  SectionProfile full;
  full.extent = ChannelExtent::full;
  full.y.reserve(2 * n - 1);
  full.ux.reserve(2 * n - 1);
  full.p.reserve(2 * n - 1);
  for (std::size_t k = n - 1; k >= 1; --k) {  // the mirrored half, y < 0
    full.y.push_back(-half_profile.y[k]);
    full.ux.push_back(half_profile.ux[k]);
    full.p.push_back(half_profile.p[k]);
  }
  for (std::size_t k = 0; k < n; ++k) {  // the axis (once) and the given half
    full.y.push_back(k == 0 ? 0.0 : half_profile.y[k]);
    full.ux.push_back(half_profile.ux[k]);
    full.p.push_back(half_profile.p[k]);
  }
  return full;
}

double flow_rate(const SectionProfile& profile) {
  validate_profile(profile);
  return trapezoid(profile.y, profile.ux);
}

double mean_pressure(const SectionProfile& profile) {
  validate_profile(profile);
  return trapezoid(profile.y, profile.p) / (profile.y.back() - profile.y.front());
}

double peak_velocity(const SectionProfile& profile) {
  validate_profile(profile);
  return *std::max_element(profile.ux.begin(), profile.ux.end());
}

double jet_area(const SectionProfile& profile) {
  validate_profile(profile);
  const ForwardIntegrals forward = forward_integrals(profile.y, profile.ux);
  return forward.velocity_squared > 0.0 ? forward.velocity * forward.velocity / forward.velocity_squared : 0.0;
}

SectionQuantities section_quantities(const SectionProfile& profile) {
  validate_profile(profile);
  SectionQuantities result;
  result.width = profile.y.back() - profile.y.front();
  result.flow_rate = trapezoid(profile.y, profile.ux);
  result.mean_velocity = result.flow_rate / result.width;
  result.mean_pressure = trapezoid(profile.y, profile.p) / result.width;
  result.peak_velocity = *std::max_element(profile.ux.begin(), profile.ux.end());
  const ForwardIntegrals forward = forward_integrals(profile.y, profile.ux);
  result.forward_flow_rate = forward.velocity;
  result.jet_area =
      forward.velocity_squared > 0.0 ? forward.velocity * forward.velocity / forward.velocity_squared : 0.0;
  return result;
}

}  // namespace indices
