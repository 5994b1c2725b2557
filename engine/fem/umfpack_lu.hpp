#pragma once
// Thin owner of an UMFPACK LU factorisation of a matrix with a fixed pattern: the symbolic
// analysis is done once and reused by every numeric factorisation (the pattern never changes).
#include <Eigen/Core>

#include "engine/fem/block_pattern.hpp"

namespace engine {

class UmfpackLu {
 public:
  UmfpackLu();
  ~UmfpackLu();
  UmfpackLu(const UmfpackLu&) = delete;
  UmfpackLu& operator=(const UmfpackLu&) = delete;

  // Numeric factorisation of `matrix` (symbolic analysis on the first call). Throws
  // LinearSolverError (singular matrix, out of memory) with UMFPACK's status.
  void factorise(const SparseMatrix& matrix);
  // x = (LU)^{-1} b with the last factorisation, without iterative refinement, so it is an exact
  // solve for the factorised matrix and a preconditioner for a later one.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  bool factorised() const { return numeric_ != nullptr; }

 private:
  const SparseMatrix* pattern_ = nullptr;  // the matrix whose arrays the factorisation read
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  double control_[20];  // UMFPACK_CONTROL
};

}  // namespace engine
