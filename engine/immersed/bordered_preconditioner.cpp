#include "engine/immersed/bordered_preconditioner.hpp"

#include <algorithm>

#include "engine/common/errors.hpp"

namespace engine {

void BorderedPreconditioner::factorise_fluid(const SparseMatrix& fluid_matrix) {
  lu_.factorise(fluid_matrix);
  auto factors = std::make_unique<LuFactors>(lu_);
  if (factors_) factors->take_reaches_if_same_pattern(*factors_);
  factors_ = std::move(factors);
  n_ = static_cast<int>(fluid_matrix.rows());
  lower_.clear();
  upper_.clear();
  inverse_block_.resize(0, 0);
  scatter_.assign(n_, 0.0);
}

void BorderedPreconditioner::reset() {
  lu_.reset();
  factors_.reset();
  lower_.clear();
  upper_.clear();
  inverse_block_.resize(0, 0);
  n_ = 0;
}

void BorderedPreconditioner::grow_inverse_block() {
  const Eigen::Index rows = static_cast<Eigen::Index>(upper_.vectors.size());
  const Eigen::Index cols = static_cast<Eigen::Index>(lower_.vectors.size());
  if (rows <= inverse_block_.rows() && cols <= inverse_block_.cols()) return;
  inverse_block_.conservativeResize(std::max(inverse_block_.rows(), std::max<Eigen::Index>(64, 2 * rows)),
                                    std::max(inverse_block_.cols(), std::max<Eigen::Index>(64, 2 * cols)));
}

int BorderedPreconditioner::add_slot(Side& side, int dof, SparseVector vector, const Side& other, bool block_row) {
  const int slot = static_cast<int>(side.vectors.size());
  side.vectors.push_back(std::move(vector));
  side.slot_of[dof] = slot;
  ++column_solves_;
  grow_inverse_block();
  // G(w_i, v_j) = w_i . v_j against every cached vector of the other side: scatter the new one
  // once, walk each of the others.
  const SparseVector& added = side.vectors.back();
  for (std::size_t k = 0; k < added.index.size(); ++k) scatter_[added.index[k]] = added.value[k];
  for (std::size_t o = 0; o < other.vectors.size(); ++o) {
    const double entry = other.vectors[o].dot(scatter_.data());
    const auto index = static_cast<Eigen::Index>(o);
    if (block_row)
      inverse_block_(slot, index) = entry;
    else
      inverse_block_(index, slot) = entry;
  }
  for (int index : added.index) scatter_[index] = 0.0;
  return slot;
}

int BorderedPreconditioner::lower_slot(int fluid_row) {
  if (const auto found = lower_.slot_of.find(fluid_row); found != lower_.slot_of.end()) return found->second;
  return add_slot(lower_, fluid_row, factors_->lower_column(fluid_row), upper_, false);
}

int BorderedPreconditioner::upper_slot(int fluid_column) {
  if (const auto found = upper_.slot_of.find(fluid_column); found != upper_.slot_of.end()) return found->second;
  return add_slot(upper_, fluid_column, factors_->upper_row(fluid_column), lower_, true);
}

void BorderedPreconditioner::set_border(const SparseMatrix& augmented) {
  if (!lu_.factorised()) throw LinearSolverError("bordered solve before the fluid block is factorised");
  const int m = static_cast<int>(augmented.rows()) - n_;
  const int* outer = augmented.outerIndexPtr();
  const int* inner = augmented.innerIndexPtr();
  const double* values = augmented.valuePtr();

  // C: the entries below the fluid block in the fluid columns; its distinct columns ascending.
  c_columns_.clear();
  for (int j = 0; j < n_; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] >= n_) {
        c_columns_.push_back(j);
        break;
      }
  c_dense_ = Eigen::MatrixXd::Zero(m, static_cast<Eigen::Index>(c_columns_.size()));
  for (std::size_t k = 0; k < c_columns_.size(); ++k)
    for (int p = outer[c_columns_[k]]; p < outer[c_columns_[k] + 1]; ++p)
      if (inner[p] >= n_) c_dense_(inner[p] - n_, static_cast<Eigen::Index>(k)) += values[p];

  // B (fluid rows of the border columns) and D; B's distinct rows ascending.
  d_ = Eigen::MatrixXd::Zero(m, m);
  b_rows_.clear();
  for (int j = n_; j < n_ + m; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      if (inner[p] < n_)
        b_rows_.push_back(inner[p]);
      else
        d_(inner[p] - n_, j - n_) += values[p];
    }
  std::sort(b_rows_.begin(), b_rows_.end());
  b_rows_.erase(std::unique(b_rows_.begin(), b_rows_.end()), b_rows_.end());
  b_dense_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(b_rows_.size()), m);
  for (int j = n_; j < n_ + m; ++j)
    for (int p = outer[j]; p < outer[j + 1]; ++p)
      if (inner[p] < n_) {
        const auto k = std::lower_bound(b_rows_.begin(), b_rows_.end(), inner[p]) - b_rows_.begin();
        b_dense_(k, j - n_) += values[p];
      }

  // Keep only what this border uses once a side caches twice as much (bounded memory and cost:
  // each new vector is dotted with every cached one of the other side).
  const auto compact = [&](Side& side, const std::vector<int>& dofs, bool rows_of_block) {
    if (side.vectors.size() <= 2 * dofs.size() + 64) return;
    Side kept;
    std::vector<int> old_slots;
    for (int dof : dofs)
      if (const auto found = side.slot_of.find(dof); found != side.slot_of.end()) {
        kept.slot_of[dof] = static_cast<int>(kept.vectors.size());
        kept.vectors.push_back(std::move(side.vectors[found->second]));
        old_slots.push_back(found->second);
      }
    Eigen::MatrixXd block(rows_of_block ? std::max<Eigen::Index>(64, 2 * old_slots.size()) : inverse_block_.rows(),
                          rows_of_block ? inverse_block_.cols() : std::max<Eigen::Index>(64, 2 * old_slots.size()));
    for (std::size_t s = 0; s < old_slots.size(); ++s) {
      if (rows_of_block)
        block.row(static_cast<Eigen::Index>(s)) = inverse_block_.row(old_slots[s]);
      else
        block.col(static_cast<Eigen::Index>(s)) = inverse_block_.col(old_slots[s]);
    }
    inverse_block_ = std::move(block);
    side = std::move(kept);
  };
  compact(upper_, c_columns_, true);
  compact(lower_, b_rows_, false);

  b_slots_.resize(b_rows_.size());
  for (std::size_t k = 0; k < b_rows_.size(); ++k) b_slots_[k] = lower_slot(b_rows_[k]);
  c_slots_.resize(c_columns_.size());
  for (std::size_t k = 0; k < c_columns_.size(); ++k) c_slots_[k] = upper_slot(c_columns_[k]);

  // S = D - C_R G B_R.
  Eigen::MatrixXd g(c_slots_.size(), b_slots_.size());
  for (std::size_t j = 0; j < b_slots_.size(); ++j)
    for (std::size_t i = 0; i < c_slots_.size(); ++i)
      g(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = inverse_block_(c_slots_[i], b_slots_[j]);
  Eigen::MatrixXd s = d_;
  s.noalias() -= c_dense_ * (g * b_dense_);
  schur_.compute(s);
  // PartialPivLU does not report singularity: a vanishing pivot leaves a zero or Inf/NaN in the
  // factors (the embedded surface's conditioning check guards the multiplier block before this).
  if (m > 0 && (!schur_.matrixLU().allFinite() || (schur_.matrixLU().diagonal().array() == 0.0).any()))
    throw LinearSolverError("the Schur complement of the surface unknowns is singular");
}

void BorderedPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
  const int m = static_cast<int>(r.size()) - n_;
  z.resize(r.size());
  Eigen::VectorXd t, x;
  lu_.solve_lower(r.head(n_), t);
  if (m > 0) {
    // (C A_f^{-1} f)_i = sum_c C(i, c) w_c . t
    Eigen::VectorXd ct(static_cast<Eigen::Index>(c_slots_.size()));
    for (std::size_t k = 0; k < c_slots_.size(); ++k) ct[static_cast<Eigen::Index>(k)] = upper_.vectors[c_slots_[k]].dot(t.data());
    const Eigen::VectorXd y = schur_.solve(r.tail(m) - c_dense_ * ct);
    const Eigen::VectorXd by = b_dense_ * y;
    for (std::size_t k = 0; k < b_slots_.size(); ++k) {
      const SparseVector& v = lower_.vectors[b_slots_[k]];
      const double weight = by[static_cast<Eigen::Index>(k)];
      for (std::size_t q = 0; q < v.index.size(); ++q) t[v.index[q]] -= weight * v.value[q];
    }
    z.tail(m) = y;
  }
  lu_.solve_upper(t, x);
  z.head(n_) = x;
}

}  // namespace engine
