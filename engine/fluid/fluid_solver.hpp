#pragma once
// The P1/P1 stabilised Navier–Stokes solver on a fixed mesh (SPEC §2): one semi-implicit step
// (Euler, or BDF2: FluidParams::time_scheme) is assemble (A(w), b) -> factorise -> solve -> accept
// (checks, energy budget). The steps are public so that an embedded-surface constraint can be
// solved around the same factorisation.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "engine/fem/block_pattern.hpp"
#include "engine/fem/umfpack_lu.hpp"
#include "engine/fluid/energy_budget.hpp"
#include "engine/fluid/fluid_params.hpp"
#include "engine/fluid/ns_kernels.hpp"

namespace engine {

struct SteadyParams {
  double tolerance = 1e-10;  // on max|u^{k+1} - u^k| / max|u^{k+1}|
  int max_iterations = 200;
  double pseudo_dt = 0.0;    // > 0: pseudo-time stepping; 0: plain Picard (Oseen) iteration
};

struct SteadyResult {
  int iterations = 0;
  double change = 0.0;  // last relative update
};

// Accumulated wall time per phase [s], for the benchmark.
struct PhaseTimes {
  double assembly = 0.0;
  double factorisation = 0.0;
  double solve = 0.0;
  double diagnostics = 0.0;
};

// Counts of the linear-algebra work done so far.
struct SolverCounts {
  long factorisations = 0;
  long direct_solves = 0;
  long krylov_solves = 0;
  long krylov_iterations = 0;
  long krylov_fallbacks = 0;  // GMRES did not converge: refactorised and solved directly
};

class FluidSolver {
 public:
  // The mesh must outlive the solver. Throws InvalidInput for bad parameters or boundary specs.
  FluidSolver(const Mesh& mesh, const FluidParams& params, std::vector<BoundarySpec> boundaries);
  FluidSolver(const FluidSolver&) = delete;
  FluidSolver& operator=(const FluidSolver&) = delete;

  // State: interleaved (u_x, u_y, p) per vertex (see fem/dof_layout.hpp) at time().
  const Eigen::VectorXd& state() const { return state_; }
  double time() const { return time_; }
  void set_state(const Eigen::VectorXd& state, double time);
  // Velocity field u0(x) and zero pressure at `time`.
  void set_velocity(const std::function<Vector2(const Point&)>& u0, double time);

  // One semi-implicit step from time() to t_new = time() + dt (pass t_new computed as
  // t0 + n dt, so time does not drift). Returns the step's energy budget.
  const EnergyBudget& step(double t_new, double dt);

  // Steady solution at time(): Picard iteration on the convection (one solve for Stokes).
  SteadyResult solve_steady(const SteadyParams& params);

  // --- The pieces of a step, for constrained solves (embedded surfaces) ---
  // A(u^n) and b for the step to t_new (Dirichlet rows replaced by identity rows).
  void assemble(double t_new, double dt);
  // A(u) and b of a steady problem at time(): no time derivative, convection (if on) advected by
  // the current state (one Picard iterate). Follow with a solve and accept(x, time()).
  void assemble_steady();
  // LU factorisation of the assembled matrix.
  void factorise();
  // x = A^{-1} rhs for the assembled matrix: a direct solve when the factorisation is of this
  // matrix, else GMRES preconditioned by the last factorisation (see LinearSolverParams).
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs);
  // Triangles (flag per triangle; empty: none) on which the projected pressure stabilisation
  // stays full and which the projection does not read: those an embedded surface cuts, whose
  // nodal pressure gradient spans a jump. Read by the next assembly; ignored by the full form.
  void exclude_from_pressure_projection(std::vector<char> triangles);
  // The projected stabilisation's xi of the current assembly: its mean on triangle t (zero where
  // the stabilisation is full there: the full form, or an excluded triangle), and its value at a
  // vertex (nullopt where no triangle of the projection touches it, or the full form). An
  // enriched pressure reads them to project its cut triangles per side.
  Vector2 projected_gradient_on(int t) const;
  std::optional<Vector2> projected_gradient_at(int vertex) const;
  // Whether step number `n` (1-based) refactorises under params().linear_solver.
  bool refactorises_at(long n) const;
  const Eigen::VectorXd& rhs() const { return rhs_; }
  const SparseMatrix& matrix() const { return matrix_; }
  const std::vector<char>& is_dirichlet() const { return is_dirichlet_; }
  // Makes `solution` the state at t_new: checks it for NaN/Inf/blow-up (throws Divergence) and
  // evaluates the energy budget; constraint_power is the power given to embedded surfaces,
  // correction the terms of an enriched pressure (engine/immersed/pressure_enrichment.hpp).
  const EnergyBudget& accept(const Eigen::VectorXd& solution, double t_new, double constraint_power = 0.0,
                             const EnergyCorrection* correction = nullptr);
  // The kernel parameters of the current assembly (1/dt of the step, 0 when steady; c0).
  KernelParams assembled_kernel_params() const {
    KernelParams k = kernel_params(assembled_inv_dt_);
    k.time_coefficient = assembled_time_coefficient_;
    return k;
  }
  // The advecting velocity w of the current assembly, interleaved like state() (pressure slots
  // unused): u^n (Euler: state() itself, valid until the step is accepted), 2 u^n - u^{n-1} (BDF2).
  const Eigen::VectorXd& advection_velocity() const { return assembled_second_order() ? extrapolated_ : state_; }
  // Whether the current assembly is a BDF2 step (false: Euler, the first BDF2 step, steady).
  bool assembled_second_order() const { return assembled_time_coefficient_ != 1.0; }
  // Index (into the boundaries given to the constructor) of the condition fixing a Dirichlet dof,
  // or -1 for a free dof.
  int dirichlet_boundary(int dof) const {
    return dirichlet_slot_[dof] < 0 ? -1 : dirichlet_[dirichlet_slot_[dof]].boundary;
  }

  // --- Diagnostics of the current state ---
  const EnergyBudget& energy() const { return energy_; }
  double flow_rate(const std::string& tag) const;  // outward int u.n over the tag
  Eigen::VectorXd velocity_component(int component) const;
  Eigen::VectorXd pressure() const;
  // Velocity as a 2-component vertex field (x0, y0, x1, y1, ...).
  std::vector<double> velocity_field() const;
  // Vorticity du_y/dx - du_x/dy: constant per triangle, averaged to vertices with area weights.
  std::vector<double> vorticity() const;

  const Mesh& mesh() const { return mesh_; }
  const FluidParams& params() const { return params_; }
  const PhaseTimes& phase_times() const { return times_; }
  const SolverCounts& solver_counts() const { return counts_; }
  long steps_taken() const { return steps_; }

  // --- Checkpoint / restart (engine/run/checkpoint.hpp) ---
  // Everything the next step reads from the previous ones: {time, steps taken, state (u^n, p^n)
  // interleaved} and, with BDF2, {dt of the last step (0: none), the state before it}. The
  // matrix, right-hand side, Dirichlet reactions and energy budget are rebuilt by every step from
  // these; the LU factors are not saved (see request_refactorisation).
  std::vector<double> checkpoint_data() const;
  // Inverse of checkpoint_data (bit for bit). Throws InvalidInput if the size does not match
  // this mesh and time scheme (3 values per vertex + 2; BDF2: twice that + 1) or the step count
  // is not a non-negative integer.
  void restore_checkpoint_data(std::span<const double> data);
  // Drops the LU factors (and UMFPACK's symbolic analysis): the next step factorises afresh
  // whatever refactorises_at says, then follows the step-index schedule again. A checkpoint
  // writer calls it after writing, so that the run that goes on and the run restarted from the
  // checkpoint (which has no factors) solve every later step with the same factors.
  void request_refactorisation();

 private:
  struct DirichletDof {
    int dof;
    int boundary;  // index into boundaries_
  };
  struct DirichletEntry {  // one entry of a Dirichlet row in the pattern
    int position;           // index into matrix_.valuePtr()
    int slot, column;       // slot: index into dirichlet_
    bool diagonal;
    double value;           // the assembled (unconstrained) value, saved before row replacement
  };

  void build_dirichlet_dofs();
  double dirichlet_value(const DirichletDof& d, double t) const;
  KernelParams kernel_params(double inv_dt) const;
  // Sets the time coefficient for a step of length dt (0: steady) and, for BDF2, extrapolated_
  // and history_.
  void set_time_history(double dt);
  // The time history h of the current assembly: u^n (Euler: state_), 2 u^n - u^{n-1}/2 (BDF2).
  const Eigen::VectorXd& time_history() const { return assembled_second_order() ? history_ : state_; }
  void assemble_system(double t_new, double inv_dt);
  // xi for the next assembly: the lumped, weight-averaged projection of the pressure gradient of
  // u^n over the triangles not excluded (with BDF2 too: extrapolating it diverged, docs/numerics.md).
  void project_pressure_gradient();
  void apply_dirichlet(double t_new);
  void check_finite_and_bounded(const Eigen::VectorXd& solution, double t_new) const;
  // The budget of u_new for the current assembly (its w, h, c0; u^n = state_, u^{n-1}).
  EnergyBudget evaluate_energy(const Eigen::VectorXd& u_new, double inv_dt, double constraint_power) const;

  const Mesh& mesh_;
  FluidParams params_;
  std::vector<BoundarySpec> boundaries_;
  std::vector<int> boundary_of_tag_;  // mesh tag -> index into boundaries_
  BlockPattern pattern_;
  SparseMatrix matrix_;
  Eigen::VectorXd rhs_;
  std::vector<DirichletDof> dirichlet_;
  std::vector<char> is_dirichlet_;
  std::vector<int> dirichlet_slot_;             // dof -> index into dirichlet_, or -1
  std::vector<DirichletEntry> dirichlet_rows_;  // reactions: r = A_original U - b_original
  Eigen::VectorXd dirichlet_rhs_;               // original b at dirichlet_ dofs

  Eigen::VectorXd state_;
  double time_ = 0.0;
  // BDF2's history: the state before state_ and the dt between them (0: none, the next step is
  // an Euler step). Only a transient step sets it.
  Eigen::VectorXd previous_state_;
  double previous_dt_ = 0.0;
  Eigen::VectorXd extrapolated_, history_;  // w and h of a BDF2 assembly (Euler reads state_)
  std::vector<char> projection_excluded_;   // per triangle (empty: none)
  Eigen::VectorXd projected_gradient_;      // xi, 2 per vertex
  std::vector<char> projected_vertex_;      // per vertex: whether a projected triangle touches it
  double assembled_time_coefficient_ = 1.0;
  double assembled_step_dt_ = 0.0;          // dt of the current assembly (0: steady)
  long steps_ = 0;
  double assembled_inv_dt_ = 0.0;  // 1/dt of the current assembly (0: steady); the energy needs it
  double time_of_assembly_ = 0.0;  // time at which the boundary data were evaluated
  EnergyBudget energy_;
  PhaseTimes times_;
  SolverCounts counts_;
  UmfpackLu lu_;
  bool factorisation_is_current_ = false;  // lu_ holds the factors of matrix_ as assembled now
};

}  // namespace engine
