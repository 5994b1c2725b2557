#include "engine/fem/lu_factors.hpp"

extern "C" {
#include <cs.h>
}
#include <umfpack.h>

#include <algorithm>
#include <string>

#include "engine/common/errors.hpp"

namespace engine {

LuFactors::LuFactors(const UmfpackLu& lu) {
  if (!lu.factorised()) throw LinearSolverError("LU factors asked for before any factorisation");
  const int n = static_cast<int>(lu.size());
  int lnz = 0, unz = 0, rows = 0, columns = 0, diagonal = 0;
  void* numeric = lu.numeric();
  if (umfpack_di_get_lunz(&lnz, &unz, &rows, &columns, &diagonal, numeric) != UMFPACK_OK || rows != n || columns != n)
    throw LinearSolverError("UMFPACK: the factor sizes could not be read");
  // L comes by rows: the same arrays are L^T by columns. U comes by columns.
  SparseMatrix lower_t(n, n), upper(n, n);
  lower_t.resizeNonZeros(lnz);
  upper.resizeNonZeros(unz);
  std::vector<int> p(n), q(n);  // the row scale R is UmfpackLu's (row_scale)
  const int status = umfpack_di_get_numeric(lower_t.outerIndexPtr(), lower_t.innerIndexPtr(), lower_t.valuePtr(),
                                            upper.outerIndexPtr(), upper.innerIndexPtr(), upper.valuePtr(), p.data(),
                                            q.data(), nullptr, nullptr, nullptr, numeric);
  if (status != UMFPACK_OK) throw LinearSolverError("UMFPACK: the factors could not be copied (status " + std::to_string(status) + ")");
  lower_ = lower_t.transpose();  // rows sorted: the unit diagonal comes first in each column
  upper_transposed_ = upper.transpose();
  for (int j = 0; j < n; ++j) {
    const int first_l = lower_.outerIndexPtr()[j], first_u = upper_transposed_.outerIndexPtr()[j];
    if (first_l == lower_.outerIndexPtr()[j + 1] || lower_.innerIndexPtr()[first_l] != j ||
        first_u == upper_transposed_.outerIndexPtr()[j + 1] || upper_transposed_.innerIndexPtr()[first_u] != j)
      throw LinearSolverError("UMFPACK: a factor lacks its diagonal entry at pivot " + std::to_string(j));
  }
  pivot_of_row_.resize(n);
  pivot_of_column_.resize(n);
  for (int k = 0; k < n; ++k) {
    pivot_of_row_[p[k]] = k;
    pivot_of_column_[q[k]] = k;
  }
  row_scale_ = lu.row_scale();
  reach_.resize(2 * static_cast<std::size_t>(n));
  work_.assign(n, 0.0);
}

namespace {

bool same_pattern(const SparseMatrix& a, const SparseMatrix& b) {
  return a.rows() == b.rows() && a.nonZeros() == b.nonZeros() &&
         std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

}  // namespace

void LuFactors::take_reaches_if_same_pattern(LuFactors& previous) {
  if (same_pattern(lower_, previous.lower_)) lower_reaches_ = std::move(previous.lower_reaches_);
  if (same_pattern(upper_transposed_, previous.upper_transposed_)) upper_reaches_ = std::move(previous.upper_reaches_);
}

SparseVector LuFactors::solve(SparseMatrix& factor, Reaches& reaches, int pivot, double scale) {
  const int n = size();
  const int* gp = factor.outerIndexPtr();
  const int* gi = factor.innerIndexPtr();
  const double* gx = factor.valuePtr();
  SparseVector v;
  if (const auto found = reaches.find(pivot); found != reaches.end()) {
    // cs_spsolve's numeric part (lower triangular, diagonal first in each column) on the
    // reach found for this pattern before: the same operations in the same order.
    ++reused_reaches_;
    v.index = found->second;
    for (int j : v.index) work_[j] = 0.0;
    work_[pivot] = scale;
    for (int j : v.index) {
      work_[j] /= gx[gp[j]];
      const double xj = work_[j];
      for (int p = gp[j] + 1; p < gp[j + 1]; ++p) work_[gi[p]] -= gx[p] * xj;
    }
  } else {
    cs_di g{static_cast<int>(factor.nonZeros()), n, n, factor.outerIndexPtr(), factor.innerIndexPtr(), factor.valuePtr(), -1};
    int unit_p[2] = {0, 1}, unit_i[1] = {pivot};
    double unit_x[1] = {scale};
    const cs_di b{1, n, 1, unit_p, unit_i, unit_x, -1};
    const int top = cs_di_spsolve(&g, &b, 0, reach_.data(), work_.data(), nullptr, 1);
    v.index.assign(reach_.begin() + top, reach_.begin() + n);
    reaches.emplace(pivot, v.index);
  }
  v.value.reserve(v.index.size());
  for (int i : v.index) v.value.push_back(work_[i]);
  return v;
}

SparseVector LuFactors::lower_column(int row) {
  return solve(lower_, lower_reaches_, pivot_of_row_.at(row), row_scale_[row]);
}

SparseVector LuFactors::upper_row(int column) {
  return solve(upper_transposed_, upper_reaches_, pivot_of_column_.at(column), 1.0);
}

}  // namespace engine
