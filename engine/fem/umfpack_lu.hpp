#pragma once
// Thin owner of an UMFPACK LU factorisation. The symbolic analysis is reused by every numeric
// factorisation of a matrix with the same pattern (the fluid's never changes) and redone when
// the pattern changes (the augmented system of a moving surface). The factorised matrix is kept,
// so the factors stay usable as a preconditioner after the caller's matrix has changed.
#include <Eigen/Core>

#include "engine/fem/block_pattern.hpp"

namespace engine {

class UmfpackLu {
 public:
  UmfpackLu();
  ~UmfpackLu();
  UmfpackLu(const UmfpackLu&) = delete;
  UmfpackLu& operator=(const UmfpackLu&) = delete;

  // Numeric factorisation of `matrix` (symbolic analysis on the first call and whenever the
  // pattern differs from the last one). Throws
  // LinearSolverError (singular matrix, out of memory) with UMFPACK's status.
  void factorise(const SparseMatrix& matrix);
  // x = (LU)^{-1} b with the last factorisation, without iterative refinement, so it is an exact
  // solve for the factorised matrix and a preconditioner for a later one.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  bool factorised() const { return numeric_ != nullptr; }
  // Drops the factors and the symbolic analysis: the next factorise() starts from scratch, as in
  // a fresh object (a checkpoint refresh, so a restarted run and an uninterrupted one factorise
  // the same matrix with the same analysis).
  void reset();
  long symbolic_analyses() const { return symbolic_analyses_; }
  Eigen::Index size() const { return factorised_.rows(); }

 private:
  SparseMatrix factorised_;  // copy of the matrix the factors belong to
  bool symbolic_matches(const SparseMatrix& matrix) const;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  double control_[20];  // UMFPACK_CONTROL
  long symbolic_analyses_ = 0;
};

}  // namespace engine
