#pragma once
// The augmented system of an embedded surface as a bordered fluid system:
//   [ A  B ] [ x ]   [ f ]      A: the fluid block (fixed mesh, fixed pattern)
//   [ C  D ] [ y ] = [ g ]      y: the unknowns that move with the surface (enriched pressure e,
//                                  multipliers λ); B, C, D: their coupling, rebuilt per placement.
// The preconditioner is the exact inverse of [A_f B; C D] where A_f is an earlier factorisation of
// the fluid block (block elimination with the Schur complement S = D - C A_f^{-1} B), so GMRES on
// the current augmented matrix needs only as many iterations as the fluid alone with A_f (the
// surface's motion changes B, C, D, never A_f). S costs no new solve when the surface moves within
// the band of fluid dofs it touched before: A_f^{-1} B = sum_r G_r B(r, :) with the cached columns
// G_r = A_f^{-1} e_r of the fluid rows r that B touches; a column is solved once per fluid
// factorisation, the first time the surface reaches its dof (docs/numerics.md, "Bordered solve").
#include <Eigen/Core>
#include <Eigen/LU>
#include <unordered_map>
#include <vector>

#include "engine/fem/block_pattern.hpp"
#include "engine/fem/umfpack_lu.hpp"

namespace engine {

class BorderedPreconditioner {
 public:
  // Factorises the fluid block (the first `fluid_size` rows and columns of the augmented matrix)
  // and drops the cached columns, which belong to the previous factorisation.
  void factorise_fluid(const SparseMatrix& fluid_matrix);
  bool has_fluid_factorisation() const { return lu_.factorised(); }
  // Takes B, C, D from the augmented matrix (fluid rows and columns first), fills the missing
  // columns G_r and factorises S. Throws LinearSolverError if S is singular.
  void set_border(const SparseMatrix& augmented);
  // z = [A_f B; C D]^{-1} r: one fluid solve, one small dense solve, one product with the columns.
  void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;
  // Drops everything: the next factorise_fluid starts afresh (checkpoint refresh).
  void reset();
  long column_solves() const { return column_solves_; }  // cached columns G_r computed
  long symbolic_analyses() const { return lu_.symbolic_analyses(); }
  int border_size() const { return static_cast<int>(c_rows_.size()); }

 private:
  struct Entry {
    int row, column;
    double value;
  };
  int slot_of(int fluid_row);  // the column of g_ holding G_r, solved on first use

  UmfpackLu lu_;
  int n_ = 0;                                   // fluid block size
  std::unordered_map<int, int> slot_of_row_;    // fluid row r -> column of g_ holding G_r
  Eigen::MatrixXd g_;                           // cached columns G_r (n x capacity)
  int used_slots_ = 0;
  std::vector<Entry> b_entries_;                // B: (fluid row, border column), by fluid row
  std::vector<int> b_rows_;                     // the distinct fluid rows of B, ascending
  std::vector<int> b_slots_;                    // their slots in g_
  std::vector<std::vector<std::pair<int, double>>> c_rows_;  // C by border row: (fluid column, value)
  Eigen::PartialPivLU<Eigen::MatrixXd> schur_;
  Eigen::MatrixXd b_dense_;                     // B restricted to b_rows_ (|rows| x m)
  long column_solves_ = 0;
};

}  // namespace engine
