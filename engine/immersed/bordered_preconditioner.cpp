#include "engine/immersed/bordered_preconditioner.hpp"

#include <algorithm>

#include "engine/common/errors.hpp"

namespace engine {

void BorderedPreconditioner::factorise_fluid(const SparseMatrix& fluid_matrix) {
  lu_.factorise(fluid_matrix);
  n_ = static_cast<int>(fluid_matrix.rows());
  slot_of_row_.clear();
  used_slots_ = 0;
}

void BorderedPreconditioner::reset() {
  lu_.reset();
  slot_of_row_.clear();
  used_slots_ = 0;
  g_.resize(0, 0);
  n_ = 0;
}

int BorderedPreconditioner::slot_of(int fluid_row) {
  if (const auto found = slot_of_row_.find(fluid_row); found != slot_of_row_.end()) return found->second;
  if (g_.rows() != n_ || used_slots_ == g_.cols()) g_.conservativeResize(n_, std::max<Eigen::Index>(64, 2 * g_.cols()));
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(n_), solution;
  unit[fluid_row] = 1.0;
  lu_.solve(unit, solution);
  g_.col(used_slots_) = solution;
  ++column_solves_;
  slot_of_row_[fluid_row] = used_slots_;
  return used_slots_++;
}

void BorderedPreconditioner::set_border(const SparseMatrix& augmented) {
  if (!lu_.factorised()) throw LinearSolverError("bordered solve before the fluid block is factorised");
  const int m = static_cast<int>(augmented.rows()) - n_;
  b_entries_.clear();
  c_rows_.assign(m, {});
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m, m);
  const int* outer = augmented.outerIndexPtr();
  const int* inner = augmented.innerIndexPtr();
  const double* values = augmented.valuePtr();
  for (int j = 0; j < n_; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] >= n_) c_rows_[inner[p] - n_].push_back({j, values[p]});
  for (int j = n_; j < n_ + m; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      if (inner[p] < n_)
        b_entries_.push_back({inner[p], j - n_, values[p]});
      else
        d(inner[p] - n_, j - n_) += values[p];
    }

  // The distinct fluid rows of B, ascending: the same border gives the same arithmetic whatever
  // the cache holds (restart bit-identity).
  std::sort(b_entries_.begin(), b_entries_.end(),
            [](const Entry& a, const Entry& b) { return a.row != b.row ? a.row < b.row : a.column < b.column; });
  b_rows_.clear();
  for (const Entry& e : b_entries_)
    if (b_rows_.empty() || b_rows_.back() != e.row) b_rows_.push_back(e.row);
  const int r = static_cast<int>(b_rows_.size());
  b_dense_ = Eigen::MatrixXd::Zero(r, m);
  for (std::size_t e = 0, k = 0; e < b_entries_.size(); ++e) {
    while (b_rows_[k] != b_entries_[e].row) ++k;
    b_dense_(static_cast<Eigen::Index>(k), b_entries_[e].column) += b_entries_[e].value;
  }

  // Keep only the columns this border uses once the cache holds twice as many (bounded memory).
  if (used_slots_ > 2 * r + 64) {
    std::unordered_map<int, int> kept;
    Eigen::MatrixXd compact(n_, std::max(64, 2 * r));
    int next = 0;
    for (int row : b_rows_)
      if (const auto found = slot_of_row_.find(row); found != slot_of_row_.end()) {
        compact.col(next) = g_.col(found->second);
        kept[row] = next++;
      }
    g_ = std::move(compact);
    slot_of_row_ = std::move(kept);
    used_slots_ = next;
  }
  b_slots_.resize(r);
  for (int k = 0; k < r; ++k) b_slots_[k] = slot_of(b_rows_[k]);

  // S = D - C A_f^{-1} B = D - (C G_R) B_R.
  Eigen::MatrixXd cg(m, r);
  for (int k = 0; k < r; ++k) {
    const auto g = g_.col(b_slots_[k]);
    for (int i = 0; i < m; ++i) {
      double sum = 0.0;
      for (const auto& [c, value] : c_rows_[i]) sum += value * g[c];
      cg(i, k) = sum;
    }
  }
  d.noalias() -= cg * b_dense_;
  schur_.compute(d);
  // PartialPivLU does not report singularity: a vanishing pivot leaves a zero or Inf/NaN in the
  // factors (the embedded surface's conditioning check guards the multiplier block before this).
  if (m > 0 && (!schur_.matrixLU().allFinite() || (schur_.matrixLU().diagonal().array() == 0.0).any()))
    throw LinearSolverError("the Schur complement of the surface unknowns is singular");
}

void BorderedPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  const int m = static_cast<int>(r.size()) - n_;
  z.resize(r.size());
  Eigen::VectorXd y;
  lu_.solve(r.head(n_), y);
  if (m == 0) {
    z = y;
    return;
  }
  Eigen::VectorXd t = r.tail(m);
  for (int i = 0; i < m; ++i)
    for (const auto& [c, value] : c_rows_[i]) t[i] -= value * y[c];
  const Eigen::VectorXd z2 = schur_.solve(t);
  const Eigen::VectorXd w = b_dense_ * z2;
  for (std::size_t k = 0; k < b_slots_.size(); ++k) y.noalias() -= w[static_cast<Eigen::Index>(k)] * g_.col(b_slots_[k]);
  z.head(n_) = y;
  z.tail(m) = z2;
}

}  // namespace engine
