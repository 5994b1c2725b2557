#include "reports/colormap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace reports {

namespace {

struct Rgb {
  double r, g, b;
};

// Moreland (2009) cool-warm, sampled at 9 points (sRGB 0-255).
constexpr std::array<Rgb, 9> kCoolWarm{{{59, 76, 192},
                                        {98, 130, 234},
                                        {141, 176, 254},
                                        {184, 208, 249},
                                        {221, 221, 221},
                                        {245, 196, 173},
                                        {244, 154, 123},
                                        {222, 96, 77},
                                        {180, 4, 38}}};

// ColorBrewer PRGn, 11 classes.
constexpr std::array<Rgb, 11> kPurpleGreen{{{64, 0, 75},
                                            {118, 42, 131},
                                            {153, 112, 171},
                                            {194, 165, 207},
                                            {231, 212, 232},
                                            {247, 247, 247},
                                            {217, 240, 211},
                                            {166, 219, 160},
                                            {90, 174, 97},
                                            {27, 120, 55},
                                            {0, 68, 27}}};

template <std::size_t N>
cv::Vec3b sample(const std::array<Rgb, N>& table, double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double f = s * static_cast<double>(N - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(f), N - 2);
  const double w = f - static_cast<double>(i);
  const Rgb& a = table[i];
  const Rgb& b = table[i + 1];
  auto mix = [w](double u, double v) { return static_cast<unsigned char>(std::lround(u + w * (v - u))); };
  return {mix(a.b, b.b), mix(a.g, b.g), mix(a.r, b.r)};
}

}  // namespace

cv::Vec3b colormap(ColorMapKind kind, double s) {
  if (std::isnan(s)) return {160, 160, 160};
  return kind == ColorMapKind::cool_warm ? sample(kCoolWarm, s) : sample(kPurpleGreen, s);
}

}  // namespace reports
