#pragma once
// Fast point location in a fixed triangulation: which triangle holds a point, and its
// barycentric coordinates. Used at every coupling iteration to rebuild the interpolation
// matrix of the embedded surface, so queries must be O(1) on average.
#include <array>
#include <optional>
#include <vector>

#include "engine/mesh/mesh.hpp"

namespace engine {

struct PointLocation {
  int triangle = -1;
  std::array<double, 3> barycentric{};  // weights of the triangle's vertices, sum 1
};

class PointLocator {
 public:
  // Builds a uniform bucket grid over the mesh's bounding box (about one triangle per bucket).
  // The mesh must outlive the locator.
  explicit PointLocator(const Mesh& mesh);

  // The triangle containing p (points on edges or vertices, and points outside by no more than
  // a relative 1e-10 of the mesh size, are found), or nullopt when p is outside the mesh.
  std::optional<PointLocation> locate(const Point& p) const;

 private:
  const Mesh& mesh_;
  Point lower_;
  double cell_size_x_ = 1.0, cell_size_y_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> bucket_start_;     // CSR offsets, size nx*ny + 1
  std::vector<int> bucket_triangles_;  // triangles overlapping each bucket
};

}  // namespace engine
