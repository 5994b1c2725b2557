#include "reports/raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reports/error.hpp"

namespace reports {

std::vector<double> component(const Field& field, int c) {
  const std::size_t n = field.values.size() / static_cast<std::size_t>(field.components);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = field.values[i * field.components + c];
  return out;
}

Raster rasterise(const TriMesh& mesh, const std::vector<std::vector<double>>& arrays, const View& view) {
  Raster r;
  r.mask = cv::Mat(view.height, view.width, CV_8U, cv::Scalar(0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& a : arrays) {
    if (a.size() != mesh.x.size()) throw ReportError("rasterise: a field does not have one value per vertex");
    r.values.emplace_back(view.height, view.width, CV_64F, cv::Scalar(nan));
  }
  // A small tolerance on the barycentric test so that pixel centres on a shared edge are never
  // lost to round-off (both triangles give the same value there).
  const double eps = 1e-12;
  for (const auto& t : mesh.triangles) {
    cv::Point2d p[3];
    for (int k = 0; k < 3; ++k) p[k] = view.to_pixel(mesh.x[t[k]], mesh.y[t[k]]);
    const double det = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
    if (std::abs(det) < 1e-300) continue;
    const double minx = std::min({p[0].x, p[1].x, p[2].x}), maxx = std::max({p[0].x, p[1].x, p[2].x});
    const double miny = std::min({p[0].y, p[1].y, p[2].y}), maxy = std::max({p[0].y, p[1].y, p[2].y});
    const int c0 = std::max(0, static_cast<int>(std::ceil(minx - 0.5)));
    const int c1 = std::min(view.width - 1, static_cast<int>(std::floor(maxx - 0.5)));
    const int r0 = std::max(0, static_cast<int>(std::ceil(miny - 0.5)));
    const int r1 = std::min(view.height - 1, static_cast<int>(std::floor(maxy - 0.5)));
    for (int row = r0; row <= r1; ++row) {
      const double py = row + 0.5;
      for (int col = c0; col <= c1; ++col) {
        const double px = col + 0.5;
        const double l1 = ((px - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (py - p[0].y)) / det;
        const double l2 = ((p[1].x - p[0].x) * (py - p[0].y) - (px - p[0].x) * (p[1].y - p[0].y)) / det;
        const double l0 = 1.0 - l1 - l2;
        if (l0 < -eps || l1 < -eps || l2 < -eps) continue;
        r.mask.at<unsigned char>(row, col) = 255;
        for (std::size_t k = 0; k < arrays.size(); ++k) {
          const auto& a = arrays[k];
          r.values[k].at<double>(row, col) = l0 * a[t[0]] + l1 * a[t[1]] + l2 * a[t[2]];
        }
      }
    }
  }
  return r;
}

}  // namespace reports
