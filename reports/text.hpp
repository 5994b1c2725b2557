#pragma once
// Anti-aliased Unicode text on images: cv::freetype::FreeType2 with DejaVu Sans (the Debian
// package fonts-dejavu-core). Positions are in pixels; `size` is the font height in pixels.
#include <opencv2/core.hpp>
#include <string>

namespace reports {

enum class HAlign { left, center, right };
enum class VAlign { baseline, top, middle, bottom };

// Default font files; ReportError if the font cannot be loaded.
inline constexpr const char* kFontRegular = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kFontBold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

struct TextStyle {
  int size = 24;
  cv::Scalar color{30, 30, 30};
  bool bold = false;
  HAlign h = HAlign::left;
  VAlign v = VAlign::baseline;
};

// Width and height (ascent + descent) of `text` in pixels.
cv::Size text_size(const std::string& text, int size, bool bold = false);
// Draws `text` anchored at `at` per the alignment; returns its bounding box.
cv::Rect draw_text(cv::Mat& image, const std::string& text, cv::Point at, const TextStyle& style);
// Draws `text` rotated 90° counter-clockwise (reads bottom to top), centred at `center`.
void draw_text_vertical(cv::Mat& image, const std::string& text, cv::Point center, const TextStyle& style);

}  // namespace reports
