#include "engine/fem/block_pattern.hpp"

#include <algorithm>

namespace engine {

BlockPattern::BlockPattern(const Mesh& mesh) : size_(dof::per_vertex * mesh.num_vertices()) {
  // Vertex adjacency (including the vertex itself), sorted.
  std::vector<std::vector<int>> neighbours(mesh.num_vertices());
  for (const auto& tri : mesh.triangles)
    for (int a : tri)
      for (int b : tri) neighbours[b].push_back(a);
  std::size_t nonzeros = 0;
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    nonzeros += 9 * list.size();
  }

  // CSC arrays: column 3b + c holds rows 3a + r for every neighbour a of b, in increasing order.
  pattern_.resize(size_, size_);
  pattern_.resizeNonZeros(static_cast<Eigen::Index>(nonzeros));
  int* outer = pattern_.outerIndexPtr();
  int* inner = pattern_.innerIndexPtr();
  int position = 0;
  for (int b = 0; b < mesh.num_vertices(); ++b)
    for (int c = 0; c < 3; ++c) {
      outer[3 * b + c] = position;
      for (int a : neighbours[b])
        for (int r = 0; r < 3; ++r) inner[position++] = 3 * a + r;
    }
  outer[size_] = position;
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + nonzeros, 0.0);

  block_start_.resize(27 * static_cast<std::size_t>(mesh.num_triangles()));
  for (int t = 0; t < mesh.num_triangles(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const auto& list = neighbours[tri[b]];
        const int rank = static_cast<int>(std::lower_bound(list.begin(), list.end(), tri[a]) - list.begin());
        for (int c = 0; c < 3; ++c) block_start_[27 * t + 9 * a + 3 * b + c] = outer[3 * tri[b] + c] + 3 * rank;
      }
  }
}

SparseMatrix BlockPattern::make_matrix() const { return pattern_; }

}  // namespace engine
