#include "engine/bodyfitted/long_lu.hpp"

#include <umfpack.h>

#include <algorithm>
#include <string>

#include "engine/common/errors.hpp"
#include "engine/fem/umfpack_lu.hpp"

namespace engine::bodyfitted {

static_assert(sizeof(SuiteSparse_long) == sizeof(long), "umfpack_dl indices are long");

LongLu::LongLu() { keep_large_blocks_on_the_heap(); }

LongLu::~LongLu() {
  if (numeric_) umfpack_dl_free_numeric(&numeric_);
  if (symbolic_) umfpack_dl_free_symbolic(&symbolic_);
}

void LongLu::factorise(const LongSparse& a) {
  const bool same = symbolic_ && a.rows() == a_.rows() && a.nonZeros() == a_.nonZeros() &&
                    std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, a_.outerIndexPtr()) &&
                    std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), a_.innerIndexPtr());
  a_ = a;
  a_.makeCompressed();
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_dl_defaults(control);
  // The pattern is structurally symmetric: the symmetric strategy (AMD on A + A^T, diagonal
  // pivots preferred) left 8.1e6 entries in L + U against the automatic choice's 13.1e6 at
  // h = 1/32 (5 727 vertices), 4.3e7 against 7.2e7 at 1/64, and factorised 2.8 times faster
  // there (bench/reference_step, docs/performance.md "The body-fitted reference's step").
  control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  if (!same) {
    if (symbolic_) umfpack_dl_free_symbolic(&symbolic_);
    const long status = umfpack_dl_symbolic(a_.rows(), a_.cols(), a_.outerIndexPtr(), a_.innerIndexPtr(), a_.valuePtr(),
                                            &symbolic_, control, info);
    if (status != UMFPACK_OK)
      throw LinearSolverError("UMFPACK (dl) symbolic analysis failed (status " + std::to_string(status) + ") for " +
                              std::to_string(a_.rows()) + " unknowns");
  }
  if (numeric_) umfpack_dl_free_numeric(&numeric_);
  numeric_ = nullptr;
  const long status =
      umfpack_dl_numeric(a_.outerIndexPtr(), a_.innerIndexPtr(), a_.valuePtr(), symbolic_, &numeric_, control, info);
  if (status != UMFPACK_OK) {
    if (numeric_) umfpack_dl_free_numeric(&numeric_);
    numeric_ = nullptr;
    throw LinearSolverError("UMFPACK (dl) numeric factorisation failed (status " + std::to_string(status) + ") for " +
                            std::to_string(a_.rows()) + " unknowns");
  }
}

Eigen::VectorXd LongLu::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size()), dx(b.size());
  Eigen::VectorXd r = b;
  const double bnorm = b.norm();
  for (int sweep = 0; sweep < 5; ++sweep) {
    apply(r, dx);
    x += dx;
    r = b - a_ * x;
    if (r.norm() <= 1e-13 * bnorm) break;
  }
  return x;
}

void LongLu::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  if (!numeric_) throw LinearSolverError("UMFPACK (dl) solve before any factorisation");
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_dl_defaults(control);
  control[UMFPACK_IRSTEP] = 0;
  z.resize(r.size());
  const long status = umfpack_dl_solve(UMFPACK_A, a_.outerIndexPtr(), a_.innerIndexPtr(), a_.valuePtr(), z.data(),
                                       r.data(), numeric_, control, info);
  if (status != UMFPACK_OK) throw LinearSolverError("UMFPACK (dl) solve failed (status " + std::to_string(status) + ")");
}

}  // namespace engine::bodyfitted
