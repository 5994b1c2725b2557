#include "reports/plot.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "reports/text.hpp"

namespace reports {

namespace {

const cv::Scalar kInk{30, 30, 30};
const cv::Scalar kGrid{228, 228, 228};
const cv::Scalar kWhite{255, 255, 255};
constexpr int kTickFont = 24, kAxisFont = 26, kTitleFont = 30, kLegendFont = 22, kNoteFont = 21;
constexpr int kShift = 4;  // sub-pixel bits for cv::line / cv::polylines
constexpr double kSub = 1 << kShift;

cv::Point sub(cv::Point2d p) { return {static_cast<int>(std::lround(p.x * kSub)), static_cast<int>(std::lround(p.y * kSub))}; }

std::string superscript(int e) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string out = e < 0 ? "⁻" : "";
  const std::string s = std::to_string(std::abs(e));
  for (char c : s) out += digits[c - '0'];
  return out;
}

std::string unicode_minus(std::string s) {
  if (s.empty() || s[0] != '-') return s;
  std::string out = "\u2212";  // the minus sign (GCC 12 warns falsely on replace() here)
  out.append(s.begin() + 1, s.end());
  return out;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  const std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos) return std::string(1, '0');  // "-0", "0.00"
  return unicode_minus(s);
}

// Polyline pieces drawn with a dash pattern (lengths in pixels; on, off, on, off ...).
void styled_polyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& color, int width,
                     LineStyle style) {
  if (pts.size() < 2 || style == LineStyle::none) return;
  const double w = std::max(2, width);
  std::vector<double> pattern;
  switch (style) {
    case LineStyle::solid: break;
    case LineStyle::dashed: pattern = {6.0 * w, 3.5 * w}; break;
    case LineStyle::dotted: pattern = {0.01, 2.6 * w}; break;
    case LineStyle::dash_dot: pattern = {6.0 * w, 2.6 * w, 0.01, 2.6 * w}; break;
    case LineStyle::none: return;
  }
  std::vector<std::vector<cv::Point>> runs;
  if (pattern.empty()) {
    runs.emplace_back();
    for (const auto& p : pts) runs.back().push_back(sub(p));
  } else {
    std::size_t k = 0;
    double left = pattern[0];
    bool on = true;
    runs.push_back({sub(pts[0])});
    for (std::size_t i = 1; i < pts.size(); ++i) {
      cv::Point2d a = pts[i - 1];
      const cv::Point2d b = pts[i];
      double len = std::hypot(b.x - a.x, b.y - a.y);
      while (len > 0) {
        if (len < left) {
          left -= len;
          if (on) runs.back().push_back(sub(b));
          break;
        }
        const double f = left / len;
        const cv::Point2d m = a + (b - a) * f;
        if (on) runs.back().push_back(sub(m));
        len -= left;
        a = m;
        k = (k + 1) % pattern.size();
        left = pattern[k];
        on = !on;
        if (on) runs.push_back({sub(m)});
      }
    }
  }
  for (auto& r : runs) {
    if (r.size() == 1) r.push_back(r.front());
    cv::polylines(img, r, false, color, width, cv::LINE_AA, kShift);
  }
}

void draw_marker(cv::Mat& img, cv::Point2d c, Marker m, const cv::Scalar& color, int r = 9) {
  const cv::Point p = sub(c);
  const int s = static_cast<int>(r * kSub);
  std::vector<cv::Point> poly;
  switch (m) {
    case Marker::none: return;
    case Marker::circle:
      cv::circle(img, p, s, color, cv::FILLED, cv::LINE_AA, kShift);
      cv::circle(img, p, s, kInk, 1, cv::LINE_AA, kShift);
      return;
    case Marker::square: poly = {p + cv::Point(-s, -s), p + cv::Point(s, -s), p + cv::Point(s, s), p + cv::Point(-s, s)}; break;
    case Marker::triangle:
      poly = {p + cv::Point(0, -s * 6 / 5), p + cv::Point(s * 11 / 10, s * 4 / 5), p + cv::Point(-s * 11 / 10, s * 4 / 5)};
      break;
    case Marker::diamond: poly = {p + cv::Point(0, -s * 13 / 10), p + cv::Point(s, 0), p + cv::Point(0, s * 13 / 10), p + cv::Point(-s, 0)}; break;
  }
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{poly}, color, cv::LINE_AA, kShift);
  cv::polylines(img, poly, true, kInk, 1, cv::LINE_AA, kShift);
}

// Hatching of bar k (none, '/', '\\', cross) so that bars differ without colour too.
void hatch(cv::Mat& img, const cv::Rect& r, std::size_t k) {
  if (k % 4 == 0 || r.width < 3 || r.height < 3) return;
  cv::Mat roi = img(r & cv::Rect(0, 0, img.cols, img.rows));
  const cv::Scalar c{255, 255, 255};
  const int step = 12, n = roi.cols + roi.rows;
  for (int d = -n; d < n; d += step) {
    if (k % 4 == 1 || k % 4 == 3) cv::line(roi, {d, roi.rows}, {d + roi.rows, 0}, c, 2, cv::LINE_AA);
    if (k % 4 == 2 || k % 4 == 3) cv::line(roi, {d, 0}, {d + roi.rows, roi.rows}, c, 2, cv::LINE_AA);
  }
}

struct Axis {
  double lo = 0, hi = 1;
  std::vector<double> ticks;
  std::vector<std::string> labels;
  std::string factor;  // "×10³" when factored out
};

Axis make_axis(double lo, double hi, bool loose, int target) {
  Axis a;
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (hi - lo <= std::abs(hi) * 1e-12 + 1e-300) {
    const double pad = std::abs(lo) > 0 ? std::abs(lo) * 0.1 : 1.0;
    lo -= pad;
    hi += pad;
  }
  a.ticks = nice_ticks(lo, hi, target);
  if (loose && a.ticks.size() >= 2) {
    const double step = a.ticks[1] - a.ticks[0];
    if (a.ticks.front() > lo + 1e-9 * step) a.ticks.insert(a.ticks.begin(), a.ticks.front() - step);
    if (a.ticks.back() < hi - 1e-9 * step) a.ticks.push_back(a.ticks.back() + step);
    a.lo = a.ticks.front();
    a.hi = a.ticks.back();
  } else {
    a.lo = lo;
    a.hi = hi;
  }
  double big = 0;
  for (double t : a.ticks) big = std::max(big, std::abs(t));
  const double step = a.ticks.size() >= 2 ? a.ticks[1] - a.ticks[0] : 1.0;
  int e = 0;
  if (big >= 1e5 || (big > 0 && big < 1e-2)) e = static_cast<int>(std::floor(std::log10(big)));
  const double scale = std::pow(10.0, -e);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step * scale) + 1e-9)));
  for (double t : a.ticks) a.labels.push_back(fixed(t * scale, decimals));
  if (e != 0) a.factor = "×10" + superscript(e);
  return a;
}

struct Layout {
  cv::Rect area;
};

void finite_range(const std::vector<double>& v, double& lo, double& hi) {
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
}

// Draws the frame, grid, ticks, labels and titles; returns the frame.
Frame draw_axes(cv::Mat& img, const std::string& title, const std::string& xlabel, const std::string& ylabel,
                const Axis& ax, const Axis& ay, bool x_ticks = true, int right = 40,
                const std::vector<std::string>& subtitle = {}) {
  int label_w = 0;
  for (const auto& l : ay.labels) label_w = std::max(label_w, text_size(l, kTickFont).width);
  const int left = 24 + kAxisFont + 16 + label_w + 14;
  const int sub_top = title.empty() ? 24 : 24 + kTitleFont + 14;
  const int top = (title.empty() ? 30 : 30 + kTitleFont + 24) + static_cast<int>(subtitle.size()) * (kNoteFont + 10);
  const int bottom = 14 + kTickFont + 14 + (xlabel.empty() ? 0 : kAxisFont + 22);
  for (std::size_t i = 0; i < subtitle.size(); ++i)
    draw_text(img, subtitle[i], {img.cols / 2, sub_top + static_cast<int>(i) * (kNoteFont + 10)},
              {kNoteFont, {70, 70, 70}, false, HAlign::center, VAlign::top});
  Frame f;
  f.area = cv::Rect(left, top, img.cols - left - right, img.rows - top - bottom);
  f.x0 = ax.lo, f.x1 = ax.hi, f.y0 = ay.lo, f.y1 = ay.hi;
  if (!title.empty())
    draw_text(img, title, {img.cols / 2, 24}, {kTitleFont, kInk, true, HAlign::center, VAlign::top});
  const cv::Rect& a = f.area;
  for (double t : ay.ticks) {
    const int y = static_cast<int>(std::lround(f.to_pixel(ax.lo, t).y));
    cv::line(img, {a.x, y}, {a.x + a.width, y}, kGrid, 1);
  }
  if (x_ticks)
    for (double t : ax.ticks) {
      const int x = static_cast<int>(std::lround(f.to_pixel(t, ay.lo).x));
      cv::line(img, {x, a.y}, {x, a.y + a.height}, kGrid, 1);
    }
  cv::rectangle(img, a, kInk, 2);
  for (std::size_t i = 0; i < ay.ticks.size(); ++i) {
    const int y = static_cast<int>(std::lround(f.to_pixel(ax.lo, ay.ticks[i]).y));
    cv::line(img, {a.x - 8, y}, {a.x, y}, kInk, 2);
    draw_text(img, ay.labels[i], {a.x - 14, y}, {kTickFont, kInk, false, HAlign::right, VAlign::middle});
  }
  if (x_ticks)
    for (std::size_t i = 0; i < ax.ticks.size(); ++i) {
      const int x = static_cast<int>(std::lround(f.to_pixel(ax.ticks[i], ay.lo).x));
      cv::line(img, {x, a.y + a.height}, {x, a.y + a.height + 8}, kInk, 2);
      draw_text(img, ax.labels[i], {x, a.y + a.height + 14}, {kTickFont, kInk, false, HAlign::center, VAlign::top});
    }
  if (!ay.factor.empty())
    draw_text(img, ay.factor, {a.x, a.y - 8}, {kTickFont, kInk, false, HAlign::left, VAlign::bottom});
  if (!ax.factor.empty())
    draw_text(img, ax.factor, {a.x + a.width, a.y + a.height + 14 + kTickFont + 8},
              {kTickFont, kInk, false, HAlign::right, VAlign::top});
  if (!xlabel.empty())
    draw_text(img, xlabel, {a.x + a.width / 2, img.rows - 16}, {kAxisFont, kInk, false, HAlign::center, VAlign::bottom});
  if (!ylabel.empty()) draw_text_vertical(img, ylabel, {24 + kAxisFont / 2, a.y + a.height / 2}, {kAxisFont, kInk});
  return f;
}

struct LegendEntry {
  std::string label;
  cv::Scalar color;
  LineStyle line = LineStyle::solid;
  Marker marker = Marker::none;
  int width = 3;
  bool box = false;  // a filled swatch (bars)
  std::size_t hatch = 0;
};

constexpr int kSample = 64, kPad = 12, kLegendRow = kLegendFont + 12, kNoteRow = kNoteFont + 10;

cv::Size legend_size(const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return {0, 0};
  int w = 0;
  for (const auto& e : entries) w = std::max(w, text_size(e.label, kLegendFont).width);
  return {w + kSample + 3 * kPad, static_cast<int>(entries.size()) * kLegendRow + kPad};
}

cv::Size notes_size(const std::vector<std::string>& notes) {
  if (notes.empty()) return {0, 0};
  int w = 0;
  for (const auto& n : notes) w = std::max(w, text_size(n, kNoteFont).width);
  return {w + 24, static_cast<int>(notes.size()) * kNoteRow + 12};
}

void box_background(cv::Mat& img, const cv::Rect& box) {
  cv::Mat roi = img(box & cv::Rect(0, 0, img.cols, img.rows));
  cv::Mat white(roi.size(), roi.type(), kWhite);
  cv::addWeighted(roi, 0.1, white, 0.9, 0, roi);
  cv::rectangle(img, box, {150, 150, 150}, 1);
}

void draw_legend_at(cv::Mat& img, const cv::Rect& box, const std::vector<LegendEntry>& entries) {
  box_background(img, box);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const int y = box.y + kPad + static_cast<int>(i) * kLegendRow + kLegendRow / 2 - 4;
    const int x = box.x + kPad;
    if (e.box) {
      const cv::Rect sw(x + 8, y - 11, kSample - 16, 22);
      cv::rectangle(img, sw, e.color, cv::FILLED);
      hatch(img, sw, e.hatch);
      cv::rectangle(img, sw, kInk, 1);
    } else {
      styled_polyline(img, {cv::Point2d(x, y), cv::Point2d(x + kSample, y)}, e.color, e.width, e.line);
      draw_marker(img, {x + kSample / 2.0, static_cast<double>(y)}, e.marker, e.color, 8);
    }
    draw_text(img, e.label, {x + kSample + kPad, y}, {kLegendFont, kInk, false, HAlign::left, VAlign::middle});
  }
}

void draw_notes_at(cv::Mat& img, const cv::Rect& box, const std::vector<std::string>& notes) {
  box_background(img, box);
  for (std::size_t i = 0; i < notes.size(); ++i)
    draw_text(img, notes[i], {box.x + 12, box.y + 8 + static_cast<int>(i) * kNoteRow},
              {kNoteFont, kInk, false, HAlign::left, VAlign::top});
}

// Puts the legend and the notes box each in a corner of the frame (different corners), the
// corners covering the fewest data points first; returns the data points covered. Draws when
// `draw`. `legend_outside`: the legend goes right of the frame instead.
long place_boxes(cv::Mat& img, const Frame& f, const std::vector<LegendEntry>& legend,
                 const std::vector<std::string>& notes, const std::vector<cv::Point2d>& occupied, bool draw,
                 bool legend_outside = false) {
  const cv::Rect& a = f.area;
  auto corner = [&](int c, cv::Size s) {
    const int x = (c % 2 == 0) ? a.x + a.width - s.width - 12 : a.x + 12;
    const int y = (c < 2) ? a.y + 12 : a.y + a.height - s.height - 12;
    return cv::Rect(cv::Point(x, y), s);
  };
  auto covered = [&](const cv::Rect& r) {
    long n = 0;
    for (const auto& p : occupied)
      if (r.contains(cv::Point(static_cast<int>(p.x), static_cast<int>(p.y)))) ++n;
    return n;
  };
  long total = 0;
  bool used[4] = {false, false, false, false};
  std::vector<cv::Rect> placed;
  auto place = [&](cv::Size s, int prefer) {
    int best = -1;
    long best_n = std::numeric_limits<long>::max();
    for (int k = 0; k < 4; ++k) {
      const int c = (prefer + k) % 4;
      if (used[c]) continue;
      const cv::Rect r = corner(c, s);
      long n = covered(r);
      for (const auto& q : placed)
        if ((q & r).area() > 0) n += 1000000;  // never on top of another box
      if (n < best_n) best_n = n, best = c;
    }
    used[best] = true;
    total += best_n;
    placed.push_back(corner(best, s));
    return placed.back();
  };
  if (!legend.empty()) {
    const cv::Size s = legend_size(legend);
    if (legend_outside) {
      if (draw) draw_legend_at(img, cv::Rect(cv::Point(a.x + a.width + 16, a.y), s), legend);
    } else {
      const cv::Rect r = place(s, 0);
      if (draw) draw_legend_at(img, r, legend);
    }
  }
  if (!notes.empty()) {
    const cv::Rect r = place(notes_size(notes), 1);
    if (draw) draw_notes_at(img, r, notes);
  }
  return total;
}

}  // namespace

cv::Scalar palette(std::size_t i) {
  // Okabe-Ito: blue, vermillion, bluish green, reddish purple, orange, sky blue, black, yellow.
  static const cv::Scalar colors[] = {{178, 114, 0},  {0, 94, 213},    {115, 158, 0},  {167, 121, 204},
                                      {0, 159, 230},  {233, 180, 86},  {0, 0, 0},      {66, 228, 240}};
  return colors[i % 8];
}
LineStyle line_style(std::size_t i) {
  static const LineStyle s[] = {LineStyle::solid, LineStyle::dashed, LineStyle::dotted, LineStyle::dash_dot};
  return s[i % 4];
}
Marker marker_kind(std::size_t i) {
  static const Marker m[] = {Marker::circle, Marker::square, Marker::triangle, Marker::diamond};
  return m[i % 4];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m == 2.5 && mag < 1) continue;  // 2.5 steps only where they stay short labels
    if (m * mag >= raw * 0.999) {
      step = m * mag;
      break;
    }
  }
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (double t = first; t <= hi + step * 1e-9; t += step) ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  if (ticks.empty()) ticks.push_back(lo);
  return ticks;
}

std::string format_number(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e5 || a < 1e-3) {
    int e = static_cast<int>(std::floor(std::log10(a)));
    double m = v / std::pow(10.0, e);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1), m);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    if (s == "10" || s == "-10") {  // rounding carried into the exponent
      s = s[0] == '-' ? "-1" : "1";
      ++e;
    }
    return unicode_minus(s) + "×10" + superscript(e);
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return unicode_minus(buf);
}

namespace {
Figure line_plot_pass(const PlotSpec& spec, double headroom, long* conflicts, int* box_h);

}  // namespace

Figure line_plot(const PlotSpec& spec) {
  // First pass: if the legend covers data in every corner, make room above the data for it.
  long conflicts = 0;
  int box_h = 0;
  Figure fig = line_plot_pass(spec, 0.0, &conflicts, &box_h);
  if (conflicts > 0 && !spec.yrange) {
    const double frac = std::min(0.6, (box_h + 30.0) / std::max(1, fig.frame.area.height));
    fig = line_plot_pass(spec, frac, nullptr, nullptr);
  }
  return fig;
}

namespace {

double error_at(const std::vector<double>& e, std::size_t i) {
  return i < e.size() && std::isfinite(e[i]) && e[i] > 0 ? e[i] : 0.0;
}

Figure line_plot_pass(const PlotSpec& spec, double headroom, long* conflicts, int* box_h) {
  Figure fig;
  fig.image = cv::Mat(spec.size, CV_8UC3, kWhite);
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const auto& s : spec.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        const double ex = error_at(s.x_error, i), ey = error_at(s.y_error, i);
        xlo = std::min(xlo, s.x[i] - ex), xhi = std::max(xhi, s.x[i] + ex);
        ylo = std::min(ylo, s.y[i] - ey), yhi = std::max(yhi, s.y[i] + ey);
      }
  }
  for (const auto& v : spec.vlines) xlo = std::min(xlo, v.x), xhi = std::max(xhi, v.x);
  if (spec.identity_line) {
    const double lo = std::min(xlo, ylo), hi = std::max(xhi, yhi);
    xlo = ylo = lo;
    xhi = yhi = hi;
  }
  if (spec.y_zero) ylo = std::min(ylo, 0.0), yhi = std::max(yhi, 0.0);
  bool scatter_only = false;  // markers without lines: keep them off the frame
  for (const auto& s : spec.series) scatter_only = scatter_only || (s.line == LineStyle::none && s.marker != Marker::none);
  if (!std::isfinite(xlo)) xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  if (scatter_only) {  // keep markers off the frame
    const double px = (xhi - xlo) * 0.08 + 1e-12 * std::abs(xhi), py = (yhi - ylo) * 0.1 + 1e-12 * std::abs(yhi);
    xlo -= px, xhi += px;
    if (!(spec.y_zero && ylo == 0)) ylo -= py;
    yhi += py;
  } else {
    const double py = (yhi - ylo) * 0.04;
    if (!(spec.y_zero && ylo == 0)) ylo -= py;
    if (!(spec.y_zero && yhi == 0)) yhi += py;
  }
  if (spec.xrange) xlo = spec.xrange->first, xhi = spec.xrange->second;
  if (spec.yrange) ylo = spec.yrange->first, yhi = spec.yrange->second;
  if (headroom > 0) yhi += (yhi - ylo) * headroom / (1 - headroom);
  const Axis ax = make_axis(xlo, xhi, !spec.xrange && !scatter_only, 8);
  const Axis ay = make_axis(ylo, yhi, !spec.yrange, 6);
  std::vector<LegendEntry> legend;
  for (const auto& v : spec.vlines)
    if (!v.label.empty()) legend.push_back({v.label, v.color, v.style, Marker::none, 2, false});
  for (const auto& s : spec.series)
    if (!s.label.empty()) legend.push_back({s.label, s.color, s.line, s.marker, s.width, false});
  if (!spec.legend.empty()) {
    legend.clear();
    for (const auto& e : spec.legend) legend.push_back({e.label, e.color, e.line, e.marker, 3, false});
  }
  const int right = spec.legend_right && !legend.empty() ? legend_size(legend).width + 40 : 40;
  fig.frame = draw_axes(fig.image, spec.title, spec.xlabel, spec.ylabel, ax, ay, true, right, spec.subtitle);
  const Frame& f = fig.frame;
  cv::Mat roi = fig.image(f.area);
  auto local = [&](double x, double y) {
    const cv::Point2d p = f.to_pixel(x, y);
    return cv::Point2d(p.x - f.area.x, p.y - f.area.y);
  };
  std::vector<cv::Point2d> occupied;
  if (spec.y_zero && ay.lo < 0 && ay.hi > 0)
    styled_polyline(roi, {local(ax.lo, 0), local(ax.hi, 0)}, {120, 120, 120}, 2, LineStyle::solid);
  if (spec.identity_line) {
    const double lo = std::max(ax.lo, ay.lo), hi = std::min(ax.hi, ay.hi);
    styled_polyline(roi, {local(lo, lo), local(hi, hi)}, {120, 120, 120}, 2, LineStyle::dashed);
  }
  for (const auto& v : spec.vlines) styled_polyline(roi, {local(v.x, ay.lo), local(v.x, ay.hi)}, v.color, 2, v.style);
  for (const auto& s : spec.series) {
    std::vector<cv::Point2d> run;
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i <= n; ++i) {
      const bool ok = i < n && std::isfinite(s.x[i]) && std::isfinite(s.y[i]);
      if (ok) {
        run.push_back(local(s.x[i], s.y[i]));
        occupied.push_back(f.to_pixel(s.x[i], s.y[i]));
      }
      if (!ok || i == n) {
        styled_polyline(roi, run, s.color, s.width, s.line);
        run.clear();
      }
    }
    if (s.line != LineStyle::none) {  // also reserve the space between samples
      for (std::size_t i = 1; i < n; ++i)
        if (std::isfinite(s.y[i]) && std::isfinite(s.y[i - 1]))
          occupied.push_back(f.to_pixel(0.5 * (s.x[i] + s.x[i - 1]), 0.5 * (s.y[i] + s.y[i - 1])));
    }
    for (std::size_t i = 0; i < n; ++i) {  // error bars: a whisker with end caps
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double ex = error_at(s.x_error, i), ey = error_at(s.y_error, i);
      const cv::Scalar c = s.color;
      if (ey > 0) {
        const cv::Point2d a = local(s.x[i], s.y[i] - ey), b = local(s.x[i], s.y[i] + ey);
        cv::line(roi, a, b, c, 2, cv::LINE_AA);
        cv::line(roi, a + cv::Point2d(-6, 0), a + cv::Point2d(6, 0), c, 2, cv::LINE_AA);
        cv::line(roi, b + cv::Point2d(-6, 0), b + cv::Point2d(6, 0), c, 2, cv::LINE_AA);
      }
      if (ex > 0) {
        const cv::Point2d a = local(s.x[i] - ex, s.y[i]), b = local(s.x[i] + ex, s.y[i]);
        cv::line(roi, a, b, c, 2, cv::LINE_AA);
        cv::line(roi, a + cv::Point2d(0, -6), a + cv::Point2d(0, 6), c, 2, cv::LINE_AA);
        cv::line(roi, b + cv::Point2d(0, -6), b + cv::Point2d(0, 6), c, 2, cv::LINE_AA);
      }
    }
    if (s.marker != Marker::none) {
      const std::size_t every = s.line == LineStyle::none ? 1 : std::max<std::size_t>(1, n / 12);
      for (std::size_t i = 0; i < n; i += every)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) draw_marker(roi, local(s.x[i], s.y[i]), s.marker, s.color);
    }
    for (std::size_t i = 0; i < std::min(n, s.point_labels.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const cv::Point2d p = f.to_pixel(s.x[i], s.y[i]);
      const bool flip = p.x > f.area.x + f.area.width * 0.8;
      draw_text(fig.image, s.point_labels[i], {static_cast<int>(p.x) + (flip ? -16 : 16), static_cast<int>(p.y) - 12},
                {20, {70, 70, 70}, false, flip ? HAlign::right : HAlign::left, VAlign::bottom});
    }
  }
  if (box_h) *box_h = std::max(spec.legend_right ? 0 : legend_size(legend).height, notes_size(spec.notes).height);
  const long overlap = place_boxes(fig.image, f, legend, spec.notes, occupied, true, spec.legend_right);
  if (conflicts) *conflicts = overlap;
  return fig;
}

}  // namespace

Figure bar_chart(const BarSpec& spec) {
  Figure fig;
  fig.image = cv::Mat(spec.size, CV_8UC3, kWhite);
  double lo = 0, hi = 0;
  for (const auto& s : spec.series) finite_range(s.values, lo, hi);
  const double span = hi - lo > 0 ? hi - lo : 1.0;
  hi += span * 0.22;  // room for value labels and the legend
  if (lo < 0) lo -= span * 0.08;
  const std::size_t nc = std::max<std::size_t>(1, spec.categories.size());
  Axis ax;
  ax.lo = 0;
  ax.hi = static_cast<double>(nc);
  const Axis ay = make_axis(lo, hi, true, 6);
  fig.frame = draw_axes(fig.image, spec.title, "", spec.ylabel, ax, ay, false);
  const Frame& f = fig.frame;
  const cv::Rect& a = f.area;
  // Category labels under the axis.
  for (std::size_t c = 0; c < spec.categories.size(); ++c) {
    const double xc = f.to_pixel(c + 0.5, 0).x;
    draw_text(fig.image, spec.categories[c], {static_cast<int>(xc), a.y + a.height + 14},
              {kTickFont, kInk, false, HAlign::center, VAlign::top});
  }
  const std::size_t ns = std::max<std::size_t>(1, spec.series.size());
  const double group = 0.8, bar = group / static_cast<double>(ns);
  const double y0 = f.to_pixel(0, 0).y;
  std::vector<cv::Point2d> occupied;
  const bool values_fit = a.width / static_cast<double>(nc * ns) > 60;
  for (std::size_t s = 0; s < spec.series.size(); ++s) {
    const auto& g = spec.series[s];
    for (std::size_t c = 0; c < nc && c < g.values.size(); ++c) {
      const double xl = f.to_pixel(c + 0.1 + bar * s, 0).x, xr = f.to_pixel(c + 0.1 + bar * (s + 1), 0).x;
      const int xm = static_cast<int>((xl + xr) / 2);
      const double v = g.values[c];
      if (!std::isfinite(v)) {
        draw_text(fig.image, "n/a", {xm, static_cast<int>(y0) - 6}, {18, {90, 90, 90}, false, HAlign::center, VAlign::bottom});
        continue;
      }
      const double yv = f.to_pixel(0, v).y;
      const cv::Rect r(cv::Point(static_cast<int>(xl) + 2, static_cast<int>(std::min(y0, yv))),
                       cv::Point(static_cast<int>(xr) - 2, static_cast<int>(std::max(y0, yv)) + 1));
      cv::rectangle(fig.image, r, g.color, cv::FILLED);
      hatch(fig.image, r, s);
      cv::rectangle(fig.image, r, kInk, 1);
      for (int y = r.y; y < r.y + r.height; y += 8) occupied.emplace_back(r.x + r.width / 2, y);
      if (values_fit) {
        const int ty = v >= 0 ? r.y - 6 : r.y + r.height + 6;
        draw_text(fig.image, format_number(v, 3), {xm, ty},
                  {18, kInk, false, HAlign::center, v >= 0 ? VAlign::bottom : VAlign::top});
        occupied.emplace_back(xm, ty - 10);
      }
    }
  }
  if (ay.lo < 0) cv::line(fig.image, {a.x, static_cast<int>(y0)}, {a.x + a.width, static_cast<int>(y0)}, kInk, 2);
  std::vector<LegendEntry> legend;
  for (std::size_t s = 0; s < spec.series.size(); ++s)
    legend.push_back({spec.series[s].label, spec.series[s].color, LineStyle::solid, Marker::none, 3, true, s});
  place_boxes(fig.image, f, legend, spec.notes, occupied, true);
  return fig;
}

Figure hbar_chart(const HBarSpec& spec) {
  Figure fig;
  fig.image = cv::Mat(spec.size, CV_8UC3, kWhite);
  double lo = 0, hi = 0;
  finite_range(spec.values, lo, hi);
  const double span = hi - lo > 0 ? hi - lo : 1.0;
  hi += span * 0.18, lo -= (lo < 0 ? span * 0.18 : 0);
  const Axis ax = make_axis(lo, hi, true, 6);
  // Left margin wide enough for the bar labels.
  int label_w = 0;
  for (const auto& l : spec.labels) label_w = std::max(label_w, text_size(l, kTickFont).width);
  const int left = label_w + 36, right = 40;
  const int top = (spec.title.empty() ? 30 : 30 + kTitleFont + 24) + static_cast<int>(spec.notes.size()) * kNoteRow;
  const int bottom = 14 + kTickFont + 14 + (spec.xlabel.empty() ? 0 : kAxisFont + 22);
  for (std::size_t i = 0; i < spec.notes.size(); ++i)
    draw_text(fig.image, spec.notes[i], {spec.size.width / 2, 30 + kTitleFont + 12 + static_cast<int>(i) * kNoteRow},
              {kNoteFont, {80, 80, 80}, false, HAlign::center, VAlign::top});
  Frame& f = fig.frame;
  f.area = cv::Rect(left, top, spec.size.width - left - right, spec.size.height - top - bottom);
  const double n = static_cast<double>(std::max<std::size_t>(1, spec.labels.size()));
  f.x0 = ax.lo, f.x1 = ax.hi, f.y0 = 0, f.y1 = n;
  const cv::Rect& a = f.area;
  if (!spec.title.empty())
    draw_text(fig.image, spec.title, {spec.size.width / 2, 24}, {kTitleFont, kInk, true, HAlign::center, VAlign::top});
  for (double t : ax.ticks) {
    const int x = static_cast<int>(std::lround(f.to_pixel(t, 0).x));
    cv::line(fig.image, {x, a.y}, {x, a.y + a.height}, kGrid, 1);
  }
  cv::rectangle(fig.image, a, kInk, 2);
  for (std::size_t i = 0; i < ax.ticks.size(); ++i) {
    const int x = static_cast<int>(std::lround(f.to_pixel(ax.ticks[i], 0).x));
    cv::line(fig.image, {x, a.y + a.height}, {x, a.y + a.height + 8}, kInk, 2);
    draw_text(fig.image, ax.labels[i], {x, a.y + a.height + 14}, {kTickFont, kInk, false, HAlign::center, VAlign::top});
  }
  if (!ax.factor.empty())
    draw_text(fig.image, ax.factor, {a.x + a.width, a.y + a.height + 14 + kTickFont + 8},
              {kTickFont, kInk, false, HAlign::right, VAlign::top});
  if (!spec.xlabel.empty())
    draw_text(fig.image, spec.xlabel, {a.x + a.width / 2, spec.size.height - 16},
              {kAxisFont, kInk, false, HAlign::center, VAlign::bottom});
  const double x0 = f.to_pixel(0, 0).x;
  std::vector<cv::Point2d> occupied;
  for (std::size_t i = 0; i < spec.labels.size(); ++i) {
    const double yc = f.to_pixel(0, n - i - 0.5).y;
    const double hh = a.height / n * 0.34;
    draw_text(fig.image, spec.labels[i], {a.x - 12, static_cast<int>(yc)},
              {kTickFont, kInk, false, HAlign::right, VAlign::middle});
    const double v = i < spec.values.size() ? spec.values[i] : std::nan("");
    if (!std::isfinite(v)) {
      draw_text(fig.image, "n/a", {static_cast<int>(x0) + 8, static_cast<int>(yc)}, {18, {90, 90, 90}, false, HAlign::left, VAlign::middle});
      continue;
    }
    const double xv = f.to_pixel(v, 0).x;
    const cv::Rect r(cv::Point(static_cast<int>(std::min(x0, xv)), static_cast<int>(yc - hh)),
                     cv::Point(static_cast<int>(std::max(x0, xv)) + 1, static_cast<int>(yc + hh)));
    const cv::Scalar color = i < spec.colors.size() ? spec.colors[i] : palette(0);
    cv::rectangle(fig.image, r, color, cv::FILLED);
    cv::rectangle(fig.image, r, kInk, 1);
    const std::string text = format_number(v, 4);
    const int tx = v >= 0 ? r.x + r.width + 8 : r.x - 8;
    draw_text(fig.image, text, {tx, static_cast<int>(yc)}, {19, kInk, false, v >= 0 ? HAlign::left : HAlign::right, VAlign::middle});
    for (int x = r.x; x < r.x + r.width; x += 8) occupied.emplace_back(x, yc);
    const int tw = text_size(text, 19).width;
    for (int k = 0; k < tw; k += 8) occupied.emplace_back(v >= 0 ? tx + k : tx - k, yc);
  }
  cv::line(fig.image, {static_cast<int>(x0), a.y}, {static_cast<int>(x0), a.y + a.height}, kInk, 2);
  std::vector<LegendEntry> legend;
  for (const auto& [label, color] : spec.legend) legend.push_back({label, color, LineStyle::solid, Marker::none, 3, true});
  place_boxes(fig.image, f, legend, {}, occupied, true);
  return fig;
}

}  // namespace reports
