#include "reports/snapshot.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "reports/error.hpp"
#include "reports/plot.hpp"
#include "reports/text.hpp"

namespace reports {

namespace {

const cv::Scalar kInk{30, 30, 30};

double nice_round(double v) {  // 1, 2, 5 x 10^k not above v
  if (!(v > 0)) return 1;
  const double m = std::pow(10.0, std::floor(std::log10(v)));
  for (double f : {5.0, 2.0, 1.0})
    if (f * m <= v) return f * m;
  return m;
}

void arrow(cv::Mat& img, cv::Point2d from, cv::Point2d to, const cv::Scalar& color, int thickness = 2) {
  const double len = std::hypot(to.x - from.x, to.y - from.y);
  if (len < 1.5) return;
  const double head = std::min(0.45, 9.0 / len);
  constexpr int shift = 4;
  auto s = [](cv::Point2d p) { return cv::Point(static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))); };
  cv::arrowedLine(img, s(from), s(to), color, thickness, cv::LINE_AA, shift, head);
}

}  // namespace

Snapshot render_snapshot(const TriMesh& mesh, const Polyline* leaflet, const SnapshotOptions& options,
                         const std::filesystem::path& file) {
  if (mesh.x.empty() || mesh.triangles.empty()) throw ReportError(file.string() + ": empty mesh");
  const bool vorticity = options.field == SnapshotField::vorticity;
  const Field& scalar = mesh.point_field(vorticity ? "vorticity" : "pressure", file);
  const double xmin = *std::min_element(mesh.x.begin(), mesh.x.end());
  const double xmax = *std::max_element(mesh.x.begin(), mesh.x.end());
  const double ymin = *std::min_element(mesh.y.begin(), mesh.y.end());
  const double ymax = *std::max_element(mesh.y.begin(), mesh.y.end());
  const bool mirror = options.mirror && ymin >= -1e-9;
  const int left = 96, right = 36, top = options.title.empty() ? 24 : 72;
  const int plot_w = options.width - left - right;
  const double scale = plot_w / (xmax - xmin);
  const int half_h = static_cast<int>(std::ceil((ymax - (mirror ? 0.0 : ymin)) * scale));
  const int plot_h = mirror ? 2 * half_h : half_h;
  const int bottom = 14 + 24 + 14 + 26 + 26 + 8 + 26 + 9 + 24 + 16;
  Snapshot snap;
  snap.image = cv::Mat(top + plot_h + bottom, options.width, CV_8UC3, cv::Scalar(255, 255, 255));
  snap.origin = {left, top};
  View half;
  half.x0 = xmin;
  half.scale = scale;
  half.y_top = mirror ? half_h / scale : ymax;
  half.width = plot_w;
  half.height = half_h;
  snap.view = half;
  snap.view.height = plot_h;

  std::vector<std::vector<double>> arrays{component(scalar, 0)};
  const Field* velocity = nullptr;
  if (options.arrows) {
    velocity = &mesh.point_field("velocity", file);
    if (velocity->components < 2) throw ReportError(file.string() + ": velocity must be a vector field");
    arrays.push_back(component(*velocity, 0));
    arrays.push_back(component(*velocity, 1));
  }
  const Raster r = rasterise(mesh, arrays, half);
  // Full field region, mirrored: row half_h + k is the reflection of row half_h - 1 - k.
  cv::Mat value(plot_h, plot_w, CV_64F), mask(plot_h, plot_w, CV_8U), ux, uy;
  if (velocity) ux.create(plot_h, plot_w, CV_64F), uy.create(plot_h, plot_w, CV_64F);
  const double odd = vorticity ? -1.0 : 1.0;
  for (int row = 0; row < plot_h; ++row) {
    const int src = row < half_h ? row : 2 * half_h - 1 - row;
    const double sign = row < half_h ? 1.0 : -1.0;
    r.values[0].row(src).copyTo(value.row(row));
    if (sign < 0 && odd < 0) value.row(row) *= -1.0;
    r.mask.row(src).copyTo(mask.row(row));
    if (velocity) {
      r.values[1].row(src).copyTo(ux.row(row));
      r.values[2].row(src).copyTo(uy.row(row));
      if (sign < 0) uy.row(row) *= -1.0;
    }
  }
  // Colour range: symmetric about zero (a neutral colour for p = 0 at the outlet, omega = 0);
  // vorticity peaks at the leaflet tip dwarf the shear layers, so its range is the 98th
  // percentile of |omega| and the colour bar says so.
  std::vector<double> mags;
  mags.reserve(static_cast<std::size_t>(plot_w) * half_h);
  for (int row = 0; row < half_h; ++row)
    for (int col = 0; col < plot_w; ++col)
      if (r.mask.at<unsigned char>(row, col)) {
        const double v = r.values[0].at<double>(row, col);
        if (std::isfinite(v)) mags.push_back(std::abs(v));
      }
  double m = 0;
  if (!mags.empty()) {
    if (vorticity) {
      const std::size_t k = static_cast<std::size_t>(0.98 * (mags.size() - 1));
      std::nth_element(mags.begin(), mags.begin() + static_cast<long>(k), mags.end());
      m = mags[k];
      const double top_v = *std::max_element(mags.begin(), mags.end());
      snap.clipped = top_v > m * 1.0001;
    } else {
      m = *std::max_element(mags.begin(), mags.end());
    }
  }
  if (!(m > 0)) m = 1;
  snap.scale.kind = vorticity ? ColorMapKind::purple_green : ColorMapKind::cool_warm;
  snap.scale.lo = options.range ? options.range->first : -m;
  snap.scale.hi = options.range ? options.range->second : m;
  if (options.range) snap.clipped = false;

  cv::Mat field = snap.image(cv::Rect(left, top, plot_w, plot_h));
  for (int row = 0; row < plot_h; ++row)
    for (int col = 0; col < plot_w; ++col)
      field.at<cv::Vec3b>(row, col) = mask.at<unsigned char>(row, col) ? snap.scale(value.at<double>(row, col))
                                                                        : cv::Vec3b(236, 236, 236);

  // Boundary edges (edges of one triangle): wall thick, inlet/outlet thin, the axis dash-dot.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  const double tol = 1e-6 * (xmax - xmin);
  auto img_pt = [&](double x, double y) { return snap.to_image(x, y); };
  auto S = [](cv::Point2d p) { return cv::Point(static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))); };
  for (const auto& [e, count] : edges) {
    if (count != 1) continue;
    const double xa = mesh.x[e.first], ya = mesh.y[e.first], xb = mesh.x[e.second], yb = mesh.y[e.second];
    if (std::abs(ya) < tol && std::abs(yb) < tol) continue;  // axis
    const bool end = (std::abs(xa - xmin) < tol && std::abs(xb - xmin) < tol) ||
                     (std::abs(xa - xmax) < tol && std::abs(xb - xmax) < tol);
    for (double sgn : mirror ? std::vector<double>{1.0, -1.0} : std::vector<double>{1.0})
      cv::line(snap.image, S(img_pt(xa, sgn * ya)), S(img_pt(xb, sgn * yb)), end ? cv::Scalar(120, 120, 120) : kInk,
               end ? 1 : 4, cv::LINE_AA, 4);
  }
  cv::Rect label_box;
  {  // axis y = 0
    const cv::Point2d a = img_pt(xmin, 0), b = img_pt(xmax, 0);
    const double dash[] = {22, 7, 4, 7};
    double x = a.x;
    int k = 0;
    while (x < b.x) {
      const double x2 = std::min(b.x, x + dash[k % 4]);
      if (k % 2 == 0) cv::line(snap.image, S({x, a.y}), S({x2, a.y}), {60, 60, 60}, 2, cv::LINE_AA, 4);
      x = x2;
      ++k;
    }
    const cv::Size ts = text_size("axis y = 0", 18);
    const cv::Rect box(static_cast<int>(a.x) + 6, static_cast<int>(a.y) - ts.height - 8, ts.width + 8, ts.height + 4);
    label_box = box;
  }

  // Velocity arrows on a regular grid (about 36 across), length proportional to |u|.
  std::string arrow_legend;
  double uref = 0, spacing_px = 0;
  if (velocity) {
    const double dx = (xmax - xmin) / 36.0;
    spacing_px = dx * scale;
    struct A {
      cv::Point2d p;
      double u, v;
    };
    std::vector<A> samples;
    for (double y = (mirror ? -ymax : ymin) + dx / 2; y < ymax; y += dx)
      for (double x = xmin + dx / 2; x < xmax; x += dx) {
        const cv::Point2d p = snap.view.to_pixel(x, y);
        const int col = static_cast<int>(p.x), row = static_cast<int>(p.y);
        if (col < 0 || row < 0 || col >= plot_w || row >= plot_h || !mask.at<unsigned char>(row, col)) continue;
        const double u = ux.at<double>(row, col), v = uy.at<double>(row, col);
        if (!std::isfinite(u) || !std::isfinite(v)) continue;
        samples.push_back({p, u, v});
        uref = std::max(uref, std::hypot(u, v));
      }
    if (uref > 0) {
      const double k = 0.95 * spacing_px / uref;
      for (const auto& s : samples) {
        const cv::Point2d from = s.p + cv::Point2d(left, top);
        arrow(snap.image, from, from + cv::Point2d(s.u * k, -s.v * k), {20, 20, 20}, 2);
      }
      const double legend_u = nice_round(uref);
      arrow_legend = format_number(legend_u, 3) + " cm/s";
      uref = legend_u * k;  // pixel length of the legend arrow
    }
  }

  if (label_box.width > 0) {
    cv::Mat roi = snap.image(label_box & cv::Rect(0, 0, snap.image.cols, snap.image.rows));
    cv::Mat white(roi.size(), roi.type(), cv::Scalar(255, 255, 255));
    cv::addWeighted(roi, 0.25, white, 0.75, 0, roi);
    draw_text(snap.image, "axis y = 0", {label_box.x + 4, label_box.y + label_box.height - 4},
              {18, {40, 40, 40}, false, HAlign::left, VAlign::bottom});
  }

  // Leaflet (and its mirror image).
  if (leaflet && leaflet->x.size() >= 2) {
    for (double sgn : mirror ? std::vector<double>{1.0, -1.0} : std::vector<double>{1.0}) {
      std::vector<cv::Point> pts;
      for (std::size_t i = 0; i < leaflet->x.size(); ++i) pts.push_back(S(img_pt(leaflet->x[i], sgn * leaflet->y[i])));
      cv::polylines(snap.image, pts, false, {255, 255, 255}, 11, cv::LINE_AA, 4);
      cv::polylines(snap.image, pts, false, {0, 0, 0}, 7, cv::LINE_AA, 4);
      cv::circle(snap.image, pts.front(), 7 * 16, {0, 0, 0}, cv::FILLED, cv::LINE_AA, 4);
    }
  }

  // Axes: x and y ticks in cm.
  const TextStyle tick{20, kInk, false, HAlign::center, VAlign::top};
  for (double t : nice_ticks(xmin, xmax, 6)) {
    const cv::Point2d p = img_pt(t, mirror ? -half.y_top : ymin);
    cv::line(snap.image, {static_cast<int>(p.x), top + plot_h}, {static_cast<int>(p.x), top + plot_h + 7}, kInk, 2);
    draw_text(snap.image, format_number(t, 3), {static_cast<int>(p.x), top + plot_h + 12}, tick);
  }
  for (double t : nice_ticks(mirror ? -ymax : ymin, ymax, 4)) {
    const cv::Point2d p = img_pt(xmin, t);
    cv::line(snap.image, {left - 7, static_cast<int>(p.y)}, {left, static_cast<int>(p.y)}, kInk, 2);
    draw_text(snap.image, format_number(t, 3), {left - 12, static_cast<int>(p.y)},
              {20, kInk, false, HAlign::right, VAlign::middle});
  }
  draw_text(snap.image, "x [cm]", {left + plot_w / 2, top + plot_h + 40}, {22, kInk, false, HAlign::center, VAlign::top});
  draw_text_vertical(snap.image, "y [cm]", {22, top + plot_h / 2}, {22, kInk});
  if (!options.title.empty())
    draw_text(snap.image, options.title, {options.width / 2, 20}, {28, kInk, true, HAlign::center, VAlign::top});

  // Colour bar (horizontal, under the x axis title).
  const int bar_y = top + plot_h + 14 + 24 + 14 + 26 + 26 + 8;
  const int bar_x = left + 40, bar_w = plot_w * 3 / 5, bar_h = 26;
  for (int c = 0; c < bar_w; ++c) {
    const cv::Vec3b col = colormap(snap.scale.kind, (c + 0.5) / bar_w);
    cv::line(snap.image, {bar_x + c, bar_y}, {bar_x + c, bar_y + bar_h - 1}, cv::Scalar(col[0], col[1], col[2]));
  }
  cv::rectangle(snap.image, cv::Rect(bar_x, bar_y, bar_w, bar_h), kInk, 1);
  for (double t : nice_ticks(snap.scale.lo, snap.scale.hi, 6)) {
    const int x = bar_x + static_cast<int>(std::lround((t - snap.scale.lo) / (snap.scale.hi - snap.scale.lo) * bar_w));
    cv::line(snap.image, {x, bar_y + bar_h}, {x, bar_y + bar_h + 6}, kInk, 2);
    draw_text(snap.image, format_number(t, 3), {x, bar_y + bar_h + 9}, tick);
  }
  std::string bar_label = vorticity ? "vorticity ω = ∂u_y/∂x − ∂u_x/∂y [1/s]" : "pressure p [dyn/cm²]";
  if (snap.clipped) bar_label += "  (colours clipped at ±" + format_number(snap.scale.hi, 3) + ")";
  draw_text(snap.image, bar_label, {bar_x, bar_y - 8}, {22, kInk, false, HAlign::left, VAlign::bottom});
  if (!arrow_legend.empty()) {
    const int ax = bar_x + bar_w + 60, ay = bar_y + bar_h / 2;
    arrow(snap.image, {static_cast<double>(ax), static_cast<double>(ay)}, {ax + uref, static_cast<double>(ay)}, {20, 20, 20}, 2);
    draw_text(snap.image, arrow_legend, {ax + static_cast<int>(uref) + 12, ay}, {22, kInk, false, HAlign::left, VAlign::middle});
    draw_text(snap.image, "velocity", {ax, bar_y - 8}, {22, kInk, false, HAlign::left, VAlign::bottom});
  }
  return snap;
}

}  // namespace reports
