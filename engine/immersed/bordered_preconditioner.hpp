#pragma once
// The augmented system of an embedded surface as a bordered fluid system:
//   [ A  B ] [ x ]   [ f ]      A: the fluid block (fixed mesh, fixed pattern)
//   [ C  D ] [ y ] = [ g ]      y: the unknowns that move with the surface (enriched pressure e,
//                                  multipliers λ); B, C, D: their coupling, rebuilt per placement.
// The preconditioner is the exact inverse of [A_f B; C D] where A_f = R^{-1} P^T L U Q^T is an
// earlier factorisation of the fluid block, by block elimination with the Schur complement
// S = D - C A_f^{-1} B. Only the few rows and columns of A_f^{-1} that the border touches enter S:
// G(c, r) = e_c^T A_f^{-1} e_r = w_c . v_r with v_r = L^{-1} P R e_r and w_c = U^{-T} Q^T e_c,
// triangular solves from a unit vector that visit only what it reaches (lu_factors.hpp), cached per
// fluid dof for the life of the factorisation: the surface's motion adds a few, never refactorises.
// One application is one fluid solve split in its halves, the border acting between them:
//   t = L^{-1} P R f;  y = S^{-1} (g - C Q U^{-1} t) with (C Q U^{-1} t)_i = sum_c C(i, c) w_c . t;
//   x = Q U^{-1} (t - sum_r v_r (B y)_r)                               (docs/numerics.md).
#include <Eigen/Core>
#include <Eigen/LU>
#include <memory>
#include <unordered_map>
#include <vector>

#include "engine/fem/block_pattern.hpp"
#include "engine/fem/lu_factors.hpp"
#include "engine/fem/umfpack_lu.hpp"

namespace engine {

class BorderedPreconditioner {
 public:
  // Factorises the fluid block (the first `fluid_size` rows and columns of the augmented matrix)
  // and drops the cached solves, which belong to the previous factorisation.
  void factorise_fluid(const SparseMatrix& fluid_matrix);
  bool has_fluid_factorisation() const { return lu_.factorised(); }
  // Takes B, C, D from the augmented matrix (fluid rows and columns first), solves the rows and
  // columns of A_f^{-1} not cached yet and factorises S. Throws LinearSolverError if S is singular.
  void set_border(const SparseMatrix& augmented);
  // z = [A_f B; C D]^{-1} r.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
  // Drops everything: the next factorise_fluid starts afresh (checkpoint refresh).
  void reset();
  long column_solves() const { return column_solves_; }  // sparse triangular solves v_r, w_c
  long symbolic_analyses() const { return lu_.symbolic_analyses(); }
  int border_size() const { return static_cast<int>(d_.rows()); }

 private:
  // The cache of one side (v_r by fluid row, or w_c by fluid column): slot of a dof, its vector.
  struct Side {
    std::unordered_map<int, int> slot_of;
    std::vector<SparseVector> vectors;
    void clear() {
      slot_of.clear();
      vectors.clear();
    }
  };
  int lower_slot(int fluid_row);     // v_r, solved (with its G entries) on first use
  int upper_slot(int fluid_column);  // w_c, likewise
  // Caches `vector` for `dof` on `side` and fills its row (block_row: upper side) or column of
  // inverse_block_ against the other side's vectors.
  int add_slot(Side& side, int dof, SparseVector vector, const Side& other, bool block_row);
  void grow_inverse_block();

  UmfpackLu lu_;
  std::unique_ptr<LuFactors> factors_;
  int n_ = 0;  // fluid block size
  Side lower_, upper_;
  Eigen::MatrixXd inverse_block_;  // G(upper slot, lower slot) = e_c^T A_f^{-1} e_r
  std::vector<double> scatter_;    // dense work vector (n), zero between uses

  // The current border: B on its distinct fluid rows, C on its distinct fluid columns (ascending,
  // so the same border gives the same arithmetic whatever the cache holds: restart bit-identity).
  std::vector<int> b_rows_, b_slots_, c_columns_, c_slots_;
  Eigen::MatrixXd b_dense_;  // |b_rows_| x m
  Eigen::MatrixXd c_dense_;  // m x |c_columns_|
  Eigen::MatrixXd d_;
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;
  long column_solves_ = 0;
};

}  // namespace engine
