#pragma once
// The factors P R A Q = L U of an UMFPACK factorisation (umfpack_lu.hpp), extracted in compressed
// columns for triangular solves with a one-entry right-hand side: CXSparse's cs_spsolve visits
// only the entries the unit vector reaches in the factor's graph, not all n. They give the few
// rows and columns of A^{-1} a small border needs (bordered_preconditioner.hpp):
//   A^{-1} = Q U^{-1} L^{-1} P R,  so  e_c^T A^{-1} e_r = upper_row(c) . lower_column(r).
#include <unordered_map>
#include <vector>

#include "engine/fem/block_pattern.hpp"
#include "engine/fem/umfpack_lu.hpp"

namespace engine {

struct SparseVector {
  std::vector<int> index;  // in the order the solve reached them
  std::vector<double> value;
  double dot(const double* dense) const {
    double sum = 0.0;
    for (std::size_t k = 0; k < index.size(); ++k) sum += value[k] * dense[index[k]];
    return sum;
  }
};

class LuFactors {
 public:
  // Copies the factors of `lu` (which must hold a factorisation).
  explicit LuFactors(const UmfpackLu& lu);
  // L^{-1} P R e_row: the row's scale folded in; A^{-1} e_row = Q U^{-1} lower_column(row).
  SparseVector lower_column(int row);
  // U^{-T} Q^T e_column: e_column^T A^{-1} = upper_row(column)^T L^{-1} P R.
  SparseVector upper_row(int column);
  int size() const { return static_cast<int>(pivot_of_row_.size()); }
  long entries() const { return lower_.nonZeros() + upper_transposed_.nonZeros(); }
  // A factor with the same pattern as `previous`'s (the symbolic analysis reused and the same
  // pivots: 8 of 9 refactorisations in the FSI bench's moving steps) reaches the same entries
  // from the same unit vector: its reaches, cached per pivot, are taken over, L's and U's each on
  // its own, and the later solves skip their depth-first search. The arithmetic is unchanged (the
  // same operations on the same entries in the same order).
  void take_reaches_if_same_pattern(LuFactors& previous);
  long reused_reaches() const { return reused_reaches_; }  // solves that skipped their search

 private:
  using Reaches = std::unordered_map<int, std::vector<int>>;  // pivot -> the entries it reaches, in order
  SparseVector solve(SparseMatrix& factor, Reaches& reaches, int pivot, double scale);
  SparseMatrix lower_;             // L, unit diagonal first in each column
  SparseMatrix upper_transposed_;  // U^T, lower triangular, diagonal first in each column
  std::vector<int> pivot_of_row_, pivot_of_column_;  // P^{-1}, Q^{-1}
  std::vector<double> row_scale_;                    // R
  std::vector<int> reach_;                           // cs_spsolve's workspace (2 n)
  std::vector<double> work_;                         // and its dense values (n)
  Reaches lower_reaches_, upper_reaches_;
  long reused_reaches_ = 0;
};

}  // namespace engine
