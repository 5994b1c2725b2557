#pragma once
// UMFPACK LU through its long-index interface (umfpack_dl_*): the body-fitted
// P2/P1 systems of the finest ladder levels pass a million unknowns, where
// Debian's int interface (umfpack_di_*, used by engine/fem/umfpack_lu) fails
// for lack of index range in its workspace (seen near 9e5 unknowns).
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace engine::bodyfitted {

using LongSparse = Eigen::SparseMatrix<double, Eigen::ColMajor, long>;

class LongLu {
 public:
  LongLu();
  ~LongLu();
  LongLu(const LongLu&) = delete;
  LongLu& operator=(const LongLu&) = delete;
  // Symbolic (when the pattern changed) and numeric factorisation; throws
  // LinearSolverError.
  void factorise(const LongSparse& a);
  // x = A^{-1} b with the last factorisation followed by iterative refinement
  // against A
  // (|b - A x| <= 1e-13 |b| or 4 sweeps).
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  // z = A^{-1} r with the last factorisation alone (no refinement): the
  // preconditioner of GMRES on a later matrix, against which refining would be
  // wasted.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
  bool factorised() const { return numeric_ != nullptr; }

 private:
  LongSparse a_;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
};

}  // namespace engine::bodyfitted
