#pragma once
// Colour maps for the field snapshots. Both are diverging (a neutral light centre for zero):
// - pressure: Moreland's "cool to warm" (blue - grey - red), perceptually near-uniform;
// - vorticity: ColorBrewer PRGn (purple = clockwise, green = counter-clockwise), safe for the
//   common colour-vision deficiencies and visibly different from the pressure map.
// Colours are BGR (OpenCV order).
#include <opencv2/core.hpp>

namespace reports {

enum class ColorMapKind { cool_warm, purple_green };

// Colour at s in [0, 1] (clamped; NaN gives mid grey).
cv::Vec3b colormap(ColorMapKind kind, double s);

// Maps a value to [0, 1] over [lo, hi].
struct ColorScale {
  ColorMapKind kind = ColorMapKind::cool_warm;
  double lo = -1, hi = 1;
  cv::Vec3b operator()(double v) const { return colormap(kind, hi > lo ? (v - lo) / (hi - lo) : 0.5); }
};

}  // namespace reports
