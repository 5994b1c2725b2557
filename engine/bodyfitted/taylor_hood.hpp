#pragma once
// P2/P1 Taylor–Hood Navier–Stokes on a SlitMesh: inf-sup stable, so no pressure
// stabilisation; the discrete continuity holds against every P1 pressure
// (global mass exactly). The system is written as a residual R(U) over every
// velocity dof (no boundary condition applied), so that
//   - Newton solves R = 0 on the free dofs (the Dirichlet dofs hold their
//   values),
//   - loads come from the residual (reaction) method: the force of the fluid on
//   a boundary part
//     is F . e = -R(v_e), v_e = e on that part's velocity nodes (and e_z x (x -
//     C) for the moment: linear, so exact in P2).
// Terms (SPEC §1–§2, the engine's conventions): rho inv_dt (u - old) . v (backward
// Euler, or BDF2 with inv_dt and old rescaled), the skew-symmetric (Temam) convection
// rho (w . grad) u . v + rho/2 (div w) u . v with w = u (Newton) or the lagged
// velocity (`advecting`, else old: the SPEC's semi-implicit step), 2 eta
// D(u):D(v) (or eta grad u : grad v), -(p, div v), -(q, div u), the body force,
// traction data and the outlet backflow term -rho/2 int min(w . n, 0) u . v.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "engine/bodyfitted/long_lu.hpp"
#include "engine/bodyfitted/slit_mesh.hpp"

namespace engine::bodyfitted {

using Vec2 = Eigen::Vector2d;
using Field = std::function<Vec2(const Point&)>;

// Conditions on one boundary tag. Components not fixed get the natural traction
// term.
struct TagCondition {
  int tag = -1;
  bool fix_x = false,
       fix_y = false;     // Dirichlet components (axis-aligned edges for a single one)
  Field value;            // the Dirichlet value (empty: zero)
  double pressure = 0;    // sigma n = -pressure n + traction on the free components
  Field traction;         // empty: zero
  bool backflow = false;  // -rho/2 int min(w . n, 0) u . v
};

enum class Convection { none, lagged, newton };

struct TaylorHoodProblem {
  double rho = 1.0, eta = 0.03;
  bool symmetric = true;  // 2 eta D(u):D(v) (the paper's form) or eta grad u : grad v
  Convection convection = Convection::none;
  double inv_dt = 0;  // the time term rho inv_dt (u - old): 1/dt (backward Euler), 3/(2 dt) (BDF2); 0: steady
  // The lagged convection's (and the backflow term's) velocity w; empty: `old` (backward Euler's
  // u^n). BDF2 sets old = (4 u^n - u^{n-1})/3 and this to 2 u^n - u^{n-1}.
  Eigen::VectorXd advecting;
  Field body_force;   // empty: zero
  std::vector<TagCondition> conditions;
};

struct NewtonReport {
  int iterations = 0;
  double residual = 0;  // max-norm of the free residual at the end
  double initial_residual = 0;
};

// How the Newton updates are solved. factorisation_cost 0: a fresh LU of every
// Jacobian. Else GMRES (to `tolerance` relative) preconditioned by the LU of an
// earlier Jacobian, refactorised by cost, the engine's rule (docs/numerics.md,
// "Refactorisation by cost"): after a solve whose GMRES iterations k times the
// solves on the LU a reach factorisation_cost plus those solves' iterations
// (the mean cost per solve would rise from then on), the next one factorises;
// at most max_age solves on one LU; a GMRES that does not converge in
// max_iterations falls back to a fresh LU.
struct FactorisationReuse {
  double factorisation_cost = 0;  // a factorisation's price in GMRES iterations
  int max_age = 100;
  int max_iterations = 80;
  double tolerance = 1e-12;
};

// What the linear solves did (cumulative over the TaylorHood's life).
struct LinearSolveCounts {
  long solves = 0, factorisations = 0, gmres_iterations = 0, fallbacks = 0;
  double seconds_factorise = 0, seconds_solve = 0, seconds_assemble = 0;
};

class TaylorHood {
 public:
  TaylorHood(const SlitMesh& mesh, TaylorHoodProblem problem);

  int num_unknowns() const { return 2 * mesh_.num_nodes() + mesh_.num_vertices; }
  int velocity_dof(int node, int c) const { return 2 * node + c; }
  int pressure_dof(int vertex) const { return 2 * mesh_.num_nodes() + vertex; }
  const SlitMesh& mesh() const { return mesh_; }
  TaylorHoodProblem& problem() { return problem_; }

  // R(U) (all dofs, no condition applied; continuity rows -(q, div u)); `old`
  // is what the time term subtracts (u^n, or BDF2's (4 u^n - u^{n-1})/3) and the
  // lagged convection's w when `advecting` is empty. With
  // `jacobian`, also dR/dU.
  Eigen::VectorXd residual(const Eigen::VectorXd& u, const Eigen::VectorXd& old, LongSparse* jacobian = nullptr) const;
  // Sets the Dirichlet values in u.
  void impose(Eigen::VectorXd& u) const;
  // Newton on the free dofs from u (Dirichlet values imposed first); one exact
  // step for a linear problem plus a check. Throws Divergence-free engine
  // errors: LinearSolverError, or Error when it does not converge within
  // max_iterations.
  NewtonReport solve(Eigen::VectorXd& u, const Eigen::VectorXd& old, int max_iterations = 25, double tolerance = 1e-10);
  // R(u) at the state the last solve returned (every dof): its reaction loads without assembling
  // it again.
  const Eigen::VectorXd& residual_at_solution() const { return residual_at_solution_; }
  const std::vector<char>& dirichlet() const { return dirichlet_; }
  void set_factorisation_reuse(const FactorisationReuse& rule) { reuse_ = rule; }
  const LinearSolveCounts& counts() const { return counts_; }

  // Quantities of a state.
  double viscous_dissipation(const Eigen::VectorXd& u) const;  // int 2 eta D:D (or eta |grad u|^2)
  double flux(const Eigen::VectorXd& u,
              int tag) const;
  // rho/2 int (u . n) |u|^2 over the tag (the kinetic-energy outflow the Temam form produces) and
  // the backflow term's dissipation -rho/2 int min(u . n, 0) |u|^2 (w = u).
  double kinetic_flux(const Eigen::VectorXd& u, int tag) const;
  double backflow_dissipation(const Eigen::VectorXd& u, int tag) const;  // int u . n over the tag (outward)
  double traction_power(const Eigen::VectorXd& u,
                        int tag) const;  // int t_data . u (the imposed traction's work)
  // Reaction load on the velocity nodes `nodes` (from the residual r = R(u)):
  // force = -sum r_i, moment about c (counter-clockwise) = -sum r_i . (e_z x
  // (x_i - c)).
  Vec2 reaction_force(const Eigen::VectorXd& r, const std::vector<int>& nodes) const;
  double reaction_moment(const Eigen::VectorXd& r, const std::vector<int>& nodes, const Point& c) const;
  // The same load by integrating the discrete traction -sigma(u_h, p_h) n over
  // the tag's edges (for comparison only: it converges slowly where the stress
  // is singular).
  Vec2 traction_force(const Eigen::VectorXd& u, int tag) const;
  double traction_moment(const Eigen::VectorXd& u, int tag, const Point& c) const;
  // Velocity nodes on the tags (vertices and midpoints), sorted and unique.
  std::vector<int> nodes_on(const std::vector<int>& tags) const;

 private:
  template <class Visit>
  void for_each_traction(const Eigen::VectorXd& u, int tag, Visit&& visit) const;
  const SlitMesh& mesh_;
  TaylorHoodProblem problem_;
  std::vector<char> dirichlet_;  // per dof
  std::vector<int> condition_of_tag_;
  // dU = J^{-1} r by the reuse rule.
  Eigen::VectorXd solve_linear(const LongSparse& j, const Eigen::VectorXd& r);
  LongLu lu_;
  FactorisationReuse reuse_;
  LinearSolveCounts counts_;
  Eigen::VectorXd residual_at_solution_;
  int lu_age_ = 0;           // solves on the current LU (its own direct one included)
  long lu_iterations_ = 0;   // their GMRES iterations
  bool refactorise_ = true;  // the next solve factorises
};

// P2 basis on a triangle at barycentric (l0, l1, l2), node order of SlitMesh.
void p2_basis(const double l[3], const Vec2 grad_l[3], double n[6], Vec2 g[6]);

}  // namespace engine::bodyfitted
