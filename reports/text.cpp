#include "reports/text.hpp"

#include <opencv2/freetype.hpp>
#include <opencv2/imgproc.hpp>

#include <mutex>

#include "reports/error.hpp"

namespace reports {

namespace {

cv::freetype::FreeType2& font(bool bold) {
  // One loaded face per weight, shared by the whole process (loading takes a few milliseconds).
  static std::once_flag once;
  static cv::Ptr<cv::freetype::FreeType2> regular, heavy;
  std::call_once(once, [] {
    try {
      regular = cv::freetype::createFreeType2();
      regular->loadFontData(kFontRegular, 0);
      heavy = cv::freetype::createFreeType2();
      heavy->loadFontData(kFontBold, 0);
    } catch (const cv::Exception& e) {
      regular.reset();
      heavy.reset();
    }
  });
  if (!regular || !heavy)
    throw ReportError(std::string("cannot load the fonts ") + kFontRegular + " / " + kFontBold +
                      " (Debian package fonts-dejavu-core)");
  return bold ? *heavy : *regular;
}

// FreeType2 is not thread-safe; the reports draw from one thread, but be safe.
std::mutex& font_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

cv::Size text_size(const std::string& text, int size, bool bold) {
  if (text.empty()) return {0, 0};
  std::lock_guard lock(font_mutex());
  int baseline = 0;
  cv::Size s = font(bold).getTextSize(text, size, -1, &baseline);
  return {s.width, s.height + baseline};
}

cv::Rect draw_text(cv::Mat& image, const std::string& text, cv::Point at, const TextStyle& style) {
  if (text.empty()) return {at, cv::Size(0, 0)};
  std::lock_guard lock(font_mutex());
  auto& f = font(style.bold);
  int descent = 0;
  const cv::Size s = f.getTextSize(text, style.size, -1, &descent);
  const int ascent = s.height;
  int x = at.x;
  if (style.h == HAlign::center) x -= s.width / 2;
  if (style.h == HAlign::right) x -= s.width;
  int baseline_y = at.y;
  switch (style.v) {
    case VAlign::baseline: break;
    case VAlign::top: baseline_y = at.y + ascent; break;
    case VAlign::middle: baseline_y = at.y + ascent / 2; break;
    case VAlign::bottom: baseline_y = at.y - descent; break;
  }
  f.putText(image, text, {x, baseline_y}, style.size, style.color, -1, cv::LINE_AA, true);
  return {x, baseline_y - ascent, s.width, ascent + descent};
}

void draw_text_vertical(cv::Mat& image, const std::string& text, cv::Point center, const TextStyle& style) {
  if (text.empty()) return;
  const cv::Size s = text_size(text, style.size, style.bold);
  cv::Mat mask(s.height + 4, s.width + 4, CV_8UC3, cv::Scalar::all(0));
  TextStyle white = style;
  white.color = cv::Scalar::all(255);
  white.h = HAlign::left;
  white.v = VAlign::top;
  draw_text(mask, text, {2, 2}, white);
  cv::Mat rotated;
  cv::rotate(mask, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = center.x - rotated.cols / 2, y0 = center.y - rotated.rows / 2;
  for (int r = 0; r < rotated.rows; ++r) {
    const int y = y0 + r;
    if (y < 0 || y >= image.rows) continue;
    for (int c = 0; c < rotated.cols; ++c) {
      const int x = x0 + c;
      if (x < 0 || x >= image.cols) continue;
      const double a = rotated.at<cv::Vec3b>(r, c)[0] / 255.0;
      if (a <= 0) continue;
      cv::Vec3b& px = image.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k) px[k] = cv::saturate_cast<uchar>(px[k] * (1 - a) + style.color[k] * a);
    }
  }
}

}  // namespace reports
