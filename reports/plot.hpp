#pragma once
// Plots with real axes, drawn with OpenCV: "nice" ticks (1, 2, 5 x 10^k), tick labels (a common
// power of ten factored out when the values are very large or small), axis titles with units,
// a legend placed in the emptiest corner, series told apart by colour AND line style (solid,
// dashed, dotted, dash-dot drawn here) and markers. Also grouped vertical bars and horizontal
// bars for signed budgets.
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace reports {

enum class LineStyle { solid, dashed, dotted, dash_dot, none };
enum class Marker { none, circle, square, triangle, diamond };

// A colour-blind-safe palette (Okabe & Ito), BGR; style(i) / marker(i) cycle in step with it so
// that two series never share colour and style.
cv::Scalar palette(std::size_t i);
LineStyle line_style(std::size_t i);
Marker marker_kind(std::size_t i);

struct Series {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y;  // non-finite values break the line
  cv::Scalar color{0, 0, 0};
  LineStyle line = LineStyle::solid;
  Marker marker = Marker::none;
  int width = 3;
  std::vector<std::string> point_labels;  // optional text beside each point (scatter plots)
  std::vector<double> x_error{}, y_error{};  // optional error bars (± half-widths; non-finite: none)
};

struct VLine {
  double x = 0;
  std::string label;  // in the legend when not empty
  cv::Scalar color{80, 80, 80};
  LineStyle style = LineStyle::dotted;
};

struct LegendItem {
  std::string label;
  cv::Scalar color{0, 0, 0};
  LineStyle line = LineStyle::solid;
  Marker marker = Marker::none;
};

struct PlotSpec {
  std::string title, xlabel, ylabel;
  std::vector<std::string> subtitle;  // lines under the title, outside the frame
  std::vector<Series> series;
  std::vector<VLine> vlines;
  std::vector<std::string> notes;  // lines of text in a box, in a corner free of data
  std::optional<std::pair<double, double>> xrange, yrange;  // default: from the data, nice-rounded
  bool y_zero = false;  // include y = 0 in the automatic range (and draw the zero line)
  bool identity_line = false;  // draw y = x (for "estimate vs truth")
  std::vector<LegendItem> legend;  // replaces the automatic legend (series + labelled vlines) when not empty
  bool legend_right = false;       // the legend right of the frame instead of inside a corner
  cv::Size size{1200, 750};
};

// The data rectangle of a drawn plot and its mapping (for tests and overlays).
struct Frame {
  cv::Rect area;  // pixel rectangle of the data region
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // data range of the rectangle
  cv::Point2d to_pixel(double x, double y) const {
    return {area.x + (x - x0) / (x1 - x0) * area.width, area.y + (y1 - y) / (y1 - y0) * area.height};
  }
};

struct Figure {
  cv::Mat image;  // CV_8UC3
  Frame frame;
};

Figure line_plot(const PlotSpec& spec);

struct BarSpec {
  std::string title, ylabel;
  std::vector<std::string> categories;  // groups along the axis (e.g. cases)
  struct Group {
    std::string label;  // legend entry
    std::vector<double> values;  // one per category; NaN: no bar ("n/a" written)
    cv::Scalar color;
  };
  std::vector<Group> series;
  std::vector<std::string> notes;
  cv::Size size{1200, 750};
};
// Grouped vertical bars: one group per category, one bar per series, value written on each bar.
Figure bar_chart(const BarSpec& spec);

struct HBarSpec {
  std::string title, xlabel;
  std::vector<std::string> labels;  // one per bar, top to bottom
  std::vector<double> values;
  std::vector<cv::Scalar> colors;  // one per bar
  std::vector<std::pair<std::string, cv::Scalar>> legend;
  std::vector<std::string> notes;  // subtitle lines under the title
  cv::Size size{1200, 750};
};
// Horizontal signed bars (budgets): labels on the left, a zero line, the value beside each bar.
Figure hbar_chart(const HBarSpec& spec);

// Exposed for tests: ticks covering [lo, hi] with about `target` intervals.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// Number formatting used by tick labels and bar values ("−" minus sign, up to `digits` significant).
std::string format_number(double v, int digits = 4);

}  // namespace reports
