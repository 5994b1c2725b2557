#include "engine/bodyfitted/long_lu.hpp"

#include <umfpack.h>

#include <algorithm>
#include <string>

#include "engine/common/errors.hpp"

namespace engine::bodyfitted {

static_assert(sizeof(SuiteSparse_long) == sizeof(long), "umfpack_dl indices are long");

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
  if (!numeric_) throw LinearSolverError("UMFPACK (dl) solve before any factorisation");
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_dl_defaults(control);
  control[UMFPACK_IRSTEP] = 0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size()), dx(b.size());
  Eigen::VectorXd r = b;
  const double bnorm = b.norm();
  for (int sweep = 0; sweep < 5; ++sweep) {
    const long status = umfpack_dl_solve(UMFPACK_A, a_.outerIndexPtr(), a_.innerIndexPtr(), a_.valuePtr(), dx.data(),
                                         r.data(), numeric_, control, info);
    if (status != UMFPACK_OK)
      throw LinearSolverError("UMFPACK (dl) solve failed (status " + std::to_string(status) + ")");
    x += dx;
    r = b - a_ * x;
    if (r.norm() <= 1e-13 * bnorm) break;
  }
  return x;
}

}  // namespace engine::bodyfitted
