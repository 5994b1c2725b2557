#pragma once
// Thin owner of an UMFPACK LU factorisation. The symbolic analysis is reused by every numeric
// factorisation of a matrix with the same pattern (the fluid's never changes) and redone when
// the pattern changes (the augmented system of a moving surface). The factorised matrix is kept,
// so the factors stay usable as a preconditioner after the caller's matrix has changed.
#include <Eigen/Core>
#include <vector>

#include "engine/fem/block_pattern.hpp"

namespace engine {

// UMFPACK allocates its numeric workspace (tens to hundreds of MB) at every factorisation and
// frees it after; glibc serves blocks that large with fresh mmap pages, so each factorisation
// (and each large assembly buffer) paid the kernel's page faults and zeroing. This keeps large
// blocks on the heap for the next use (docs/performance.md, "One solve per moving step, and the
// allocator"). Process-wide, once: a worker runs one case.
void keep_large_blocks_on_the_heap();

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
  // The two halves of solve(), with A^{-1} = Q U^{-1} L^{-1} P R (lu_factors.hpp):
  // t = L^{-1} P R b, then x = Q U^{-1} t; a border can act on t between them.
  void solve_lower(const Eigen::VectorXd& b, Eigen::VectorXd& t) const;
  void solve_upper(const Eigen::VectorXd& t, Eigen::VectorXd& x) const;
  bool factorised() const { return numeric_ != nullptr; }
  void* numeric() const { return numeric_; }  // for LuFactors' extraction
  // R as a multiplier per row (UMFPACK stores it as a divisor or a multiplier).
  const std::vector<double>& row_scale() const { return row_scale_; }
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
  std::vector<double> row_scale_;
  mutable std::vector<int> wi_;       // umfpack_di_wsolve's workspaces: no allocation per solve
  mutable std::vector<double> w_;
  void solve_system(int sys, const double* b, double* x) const;
  long symbolic_analyses_ = 0;
};

}  // namespace engine
