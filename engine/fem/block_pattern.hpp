#pragma once
// Fixed sparsity pattern of the fluid matrix and a precomputed scatter map, so each time step
// only overwrites values: the pattern (and UMFPACK's symbolic analysis) never changes.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "engine/fem/dof_layout.hpp"
#include "engine/mesh/mesh.hpp"

namespace engine {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Matrix9 = Eigen::Matrix<double, 9, 9>;
using Vector9 = Eigen::Matrix<double, 9, 1>;

class BlockPattern {
 public:
  // Pattern: a full 3x3 block for every pair of vertices that share a triangle.
  explicit BlockPattern(const Mesh& mesh);

  // A matrix with this pattern and zero values.
  SparseMatrix make_matrix() const;

  // Adds a local 9x9 matrix (local dof 3a + c, a the triangle's vertex, c the component) of
  // triangle t into `matrix`, which must have been made by make_matrix().
  void add(SparseMatrix& matrix, int t, const Matrix9& local) const {
    double* values = matrix.valuePtr();
    const int* start = &block_start_[27 * static_cast<std::size_t>(t)];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c) {
          double* column = values + start[9 * a + 3 * b + c];
          column[0] += local(3 * a, 3 * b + c);
          column[1] += local(3 * a + 1, 3 * b + c);
          column[2] += local(3 * a + 2, 3 * b + c);
        }
  }

  int size() const { return size_; }

 private:
  int size_ = 0;
  SparseMatrix pattern_;
  // For triangle t, vertex pair (a, b) and column component c: the value index of the entry
  // (row 3 v_a, column 3 v_b + c); rows 3 v_a + 1 and + 2 follow contiguously.
  std::vector<int> block_start_;
};

}  // namespace engine
