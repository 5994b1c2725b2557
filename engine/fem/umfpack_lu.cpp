#include "engine/fem/umfpack_lu.hpp"

#include <malloc.h>
#include <umfpack.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <string>

#include "engine/common/errors.hpp"

namespace engine {

static_assert(UMFPACK_CONTROL == 20, "control_ is sized for UMFPACK_CONTROL");

// A fresh fluid LU took 101 ms at h = 1/32 and 475 ms at 1/64 with glibc's mmap for large
// blocks, 35 and 196 ms with them kept on the heap: no mmap for large blocks, and a trim threshold
// above the workspace.
void keep_large_blocks_on_the_heap() {
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  });
}

UmfpackLu::UmfpackLu() {
  keep_large_blocks_on_the_heap();
  umfpack_di_defaults(control_);
  // The pattern is structurally symmetric (a full 3x3 block per vertex pair): AMD on A + A^T
  // with diagonal pivoting preferred measured 2-3x faster than the unsymmetric COLAMD strategy
  // on the fluid matrix (docs/performance.md). AVS_UMFPACK_ORDERING overrides for experiments.
  control_[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  if (const char* s = std::getenv("AVS_UMFPACK_ORDERING")) control_[UMFPACK_ORDERING] = std::atof(s);
}

UmfpackLu::~UmfpackLu() {
  if (numeric_) umfpack_di_free_numeric(&numeric_);
  if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
}

void UmfpackLu::reset() {
  if (numeric_) umfpack_di_free_numeric(&numeric_);
  if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
  numeric_ = nullptr;
  symbolic_ = nullptr;
  factorised_ = SparseMatrix();
}

bool UmfpackLu::symbolic_matches(const SparseMatrix& a) const {
  if (!symbolic_ || a.rows() != factorised_.rows() || a.nonZeros() != factorised_.nonZeros()) return false;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, factorised_.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), factorised_.innerIndexPtr());
}

void UmfpackLu::factorise(const SparseMatrix& a) {
  double info[UMFPACK_INFO];
  if (symbolic_ && !symbolic_matches(a)) umfpack_di_free_symbolic(&symbolic_);
  if (!symbolic_) {
    ++symbolic_analyses_;
    const int status = umfpack_di_symbolic(static_cast<int>(a.rows()), static_cast<int>(a.cols()), a.outerIndexPtr(),
                                           a.innerIndexPtr(), a.valuePtr(), &symbolic_, control_, info);
    if (status != UMFPACK_OK)
      throw LinearSolverError("UMFPACK symbolic analysis failed (status " + std::to_string(status) + ") for " +
                              std::to_string(a.rows()) + " unknowns");
  }
  if (numeric_) umfpack_di_free_numeric(&numeric_);
  factorised_ = a;
  const int status =
      umfpack_di_numeric(a.outerIndexPtr(), a.innerIndexPtr(), a.valuePtr(), symbolic_, &numeric_, control_, info);
  if (status != UMFPACK_OK) {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    numeric_ = nullptr;
    factorised_ = SparseMatrix();
    throw LinearSolverError(status == UMFPACK_WARNING_singular_matrix
                                ? "UMFPACK: the fluid matrix is singular (do the boundary conditions fix the velocity?)"
                                : "UMFPACK numeric factorisation failed (status " + std::to_string(status) + ")");
  }
  const int n = static_cast<int>(a.rows());
  row_scale_.resize(n);
  int do_recip = 0;
  umfpack_di_get_numeric(nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, &do_recip,
                         row_scale_.data(), numeric_);
  if (!do_recip)
    for (double& s : row_scale_) s = 1.0 / s;
}

void UmfpackLu::solve_system(int sys, const double* b, double* x) const {
  if (!numeric_) throw LinearSolverError("UMFPACK solve before any factorisation");
  double control[UMFPACK_CONTROL];
  std::copy(control_, control_ + UMFPACK_CONTROL, control);
  control[UMFPACK_IRSTEP] = 0;  // plain LU solve: exact for factorised_, a preconditioner otherwise
  const std::size_t n = static_cast<std::size_t>(factorised_.rows());
  wi_.resize(n);
  w_.resize(5 * n);
  double info[UMFPACK_INFO];
  const int status = umfpack_di_wsolve(sys, factorised_.outerIndexPtr(), factorised_.innerIndexPtr(),
                                       factorised_.valuePtr(), x, b, numeric_, control, info, wi_.data(), w_.data());
  if (status != UMFPACK_OK) throw LinearSolverError("UMFPACK solve failed (status " + std::to_string(status) + ")");
}

void UmfpackLu::solve_lower(const Eigen::VectorXd& b, Eigen::VectorXd& t) const {
  const Eigen::VectorXd scaled = b.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(row_scale_.data(), b.size()));
  t.resize(b.size());
  solve_system(UMFPACK_Pt_L, scaled.data(), t.data());
}

void UmfpackLu::solve_upper(const Eigen::VectorXd& t, Eigen::VectorXd& x) const {
  x.resize(t.size());
  solve_system(UMFPACK_U_Qt, t.data(), x.data());
}

void UmfpackLu::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  if (b.size() != factorised_.rows()) throw LinearSolverError("UMFPACK solve with a right-hand side of another size");
  x.resize(b.size());
  solve_system(UMFPACK_A, b.data(), x.data());
}

}  // namespace engine
