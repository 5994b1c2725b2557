#include "engine/mesh/point_locator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/common/errors.hpp"

namespace engine {

namespace {

// Barycentric weights down to -1e-12 are rounding of points on an edge or a vertex.
constexpr double barycentric_tolerance = 1e-12;
// Points this far outside the mesh, relative to the size of its bounding box, still belong to it.
constexpr double outside_tolerance = 1e-10;

double cross(const Point& u, const Point& v) { return u.x() * v.y() - u.y() * v.x(); }

// Index of the bucket holding `offset` from the lower corner; clamped so that points on the
// upper side of the box (and within the tolerance outside it) fall in the last bucket.
int bucket_index(double offset, double cell_size, int count) {
  const double index = std::floor(offset / cell_size);
  return static_cast<int>(std::clamp(index, 0.0, static_cast<double>(count - 1)));
}

// Each weight is the area opposite its vertex, so points on an edge get an exact zero.
std::array<double, 3> barycentric(const Mesh& mesh, int t, const Point& p) {
  const Point& a = mesh.vertices[mesh.triangles[t][0]];
  const Point& b = mesh.vertices[mesh.triangles[t][1]];
  const Point& c = mesh.vertices[mesh.triangles[t][2]];
  const double twice_area = cross(b - a, c - a);
  return {cross(b - p, c - p) / twice_area, cross(c - p, a - p) / twice_area,
          cross(a - p, b - p) / twice_area};
}

// Distance from p (with weights `weights` in triangle t) to the farthest edge line it is
// outside of: the weight of a vertex is the distance to the opposite edge over the height.
double distance_outside(const Mesh& mesh, int t, const std::array<double, 3>& weights) {
  const double twice_area = 2.0 * mesh.area(t);
  double distance = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (weights[k] >= 0.0) continue;
    const Point edge = mesh.vertices[mesh.triangles[t][(k + 2) % 3]] -
                       mesh.vertices[mesh.triangles[t][(k + 1) % 3]];
    distance = std::max(distance, -weights[k] * twice_area / edge.norm());
  }
  return distance;
}

PointLocation clamped_location(int t, std::array<double, 3> weights) {
  double sum = 0.0;
  for (double& weight : weights) {
    weight = std::max(weight, 0.0);
    sum += weight;
  }
  for (double& weight : weights) weight /= sum;
  return {t, weights};
}

}  // namespace

PointLocator::PointLocator(const Mesh& mesh) : mesh_(mesh), lower_(Point::Zero()) {
  const int num_triangles = mesh.num_triangles();
  bucket_start_.assign(2, 0);
  if (num_triangles == 0) return;

  Eigen::AlignedBox2d box;
  for (const auto& triangle : mesh.triangles) {
    for (int v : triangle) box.extend(mesh.vertices[v]);
  }
  const Point size = box.sizes();
  if (!(size.x() > 0.0 && size.y() > 0.0)) {
    throw MeshError("point locator: the mesh's triangles are degenerate (bounding box " +
                    to_text(size.x()) + " x " + to_text(size.y()) + ")");
  }
  // nx * ny ~ number of triangles with square-ish buckets: nx / ny ~ width / height.
  const double aspect = size.x() / size.y();
  const auto bucket_count = [num_triangles](double value) {
    return static_cast<int>(std::clamp(std::round(value), 1.0, static_cast<double>(num_triangles)));
  };
  nx_ = bucket_count(std::sqrt(num_triangles * aspect));
  ny_ = bucket_count(std::sqrt(num_triangles / aspect));
  lower_ = box.min();
  cell_size_x_ = size.x() / nx_;
  cell_size_y_ = size.y() / ny_;

  // Register each triangle in every bucket its bounding box (grown by the tolerance) overlaps,
  // in two passes to fill the CSR arrays: count, then place.
  const double margin = outside_tolerance * std::max(size.x(), size.y());
  std::vector<std::array<int, 4>> ranges(num_triangles);  // x first, x last, y first, y last
  std::vector<int> counts(static_cast<std::size_t>(nx_) * ny_, 0);
  for (int t = 0; t < num_triangles; ++t) {
    Eigen::AlignedBox2d triangle_box;
    for (int v : mesh.triangles[t]) triangle_box.extend(mesh.vertices[v]);
    const Point low = triangle_box.min() - lower_ - Point::Constant(margin);
    const Point high = triangle_box.max() - lower_ + Point::Constant(margin);
    ranges[t] = {
        bucket_index(low.x(), cell_size_x_, nx_), bucket_index(high.x(), cell_size_x_, nx_),
        bucket_index(low.y(), cell_size_y_, ny_), bucket_index(high.y(), cell_size_y_, ny_)};
    for (int j = ranges[t][2]; j <= ranges[t][3]; ++j) {
      for (int i = ranges[t][0]; i <= ranges[t][1]; ++i) ++counts[j * nx_ + i];
    }
  }
  bucket_start_.assign(counts.size() + 1, 0);
  for (std::size_t b = 0; b < counts.size(); ++b)
    bucket_start_[b + 1] = bucket_start_[b] + counts[b];
  bucket_triangles_.resize(bucket_start_.back());
  std::vector<int> next(bucket_start_.begin(), bucket_start_.end() - 1);
  for (int t = 0; t < num_triangles; ++t) {
    for (int j = ranges[t][2]; j <= ranges[t][3]; ++j) {
      for (int i = ranges[t][0]; i <= ranges[t][1]; ++i) bucket_triangles_[next[j * nx_ + i]++] = t;
    }
  }
}

std::optional<PointLocation> PointLocator::locate(const Point& p) const {
  const double width = cell_size_x_ * nx_, height = cell_size_y_ * ny_;
  const double tolerance = outside_tolerance * std::max(width, height);
  const Point offset = p - lower_;
  // Written so that NaN coordinates are rejected too.
  const bool in_box = offset.x() >= -tolerance && offset.x() <= width + tolerance &&
                      offset.y() >= -tolerance && offset.y() <= height + tolerance;
  if (!in_box || bucket_triangles_.empty()) return std::nullopt;

  const int bucket = bucket_index(offset.y(), cell_size_y_, ny_) * nx_ +
                     bucket_index(offset.x(), cell_size_x_, nx_);
  int best_triangle = -1;
  std::array<double, 3> best_weights{};
  double best_smallest = -std::numeric_limits<double>::infinity();
  for (int k = bucket_start_[bucket]; k < bucket_start_[bucket + 1]; ++k) {
    const int t = bucket_triangles_[k];
    const std::array<double, 3> weights = barycentric(mesh_, t, p);
    const double smallest = std::min({weights[0], weights[1], weights[2]});
    if (smallest > best_smallest) {
      best_smallest = smallest;
      best_triangle = t;
      best_weights = weights;
      if (smallest >= 0.0) break;  // inside or on the boundary: no better candidate exists
    }
  }
  if (best_triangle < 0) return std::nullopt;
  if (best_smallest < -barycentric_tolerance &&
      distance_outside(mesh_, best_triangle, best_weights) > tolerance) {
    return std::nullopt;
  }
  return clamped_location(best_triangle, best_weights);
}

}  // namespace engine
