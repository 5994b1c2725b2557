#pragma once
// The fluid step with the kinematic constraint of an embedded surface (SPEC §2):
//   [ A   K~^T ] [ U ]   [ b   ]
//   [ K   0    ] [ λ ] = [ U_Σ ]
// and, with a pressure enrichment (pressure_enrichment.hpp), its unknowns e bordered beside λ:
//   [ A  B  K~^T ] [ U ]   [ b   ]
//   [ C  D  0    ] [ e ] = [ 0   ]
//   [ K  0  0    ] [ λ ]   [ U_Σ ]
// A, b: the fluid's assembled step (Dirichlet rows identity); K: interpolation at the surface
// points; K~^T: K^T without the Dirichlet rows (their equations are replaced). The fluid receives
// the force -λ_i at x_i, so λ_i is the load of the fluid on the surface (F = Λ, SPEC §2).
//
// Linear algebra (docs/numerics.md), three ways:
// - bordered: GMRES on the augmented matrix, preconditioned by the fluid block's own
//   factorisation (refactorised when asked) bordered with the Schur complement of (e, λ)
//   (bordered_preconditioner.hpp). The surface's motion never refactorises the fluid block.
// - monolithic: the augmented matrix is factorised by UMFPACK when asked (refactorise = true),
//   when no factorisation exists, when the enriched unknowns changed, or when GMRES fails;
//   otherwise GMRES preconditioned with the last factorisation solves it.
// - adaptive: per prepare(), bordered when the surface points differ from the last prepare's
//   (the surface moves: the monolithic LU would refactorise for it) and monolithic while they are
//   the same (the surface rests: one augmented LU serves every step until the fluid's schedule
//   refactorises, where the bordered solve rebuilds its Schur complement's cache at each fluid
//   refactorisation). A switch to the bordered solve refactorises the fluid block (its LU is as
//   old as the last moving phase). request_refactorisation() forgets the last points.
#include <Eigen/Core>
#include <array>
#include <functional>

#include "engine/fem/gmres.hpp"
#include "engine/fem/umfpack_lu.hpp"
#include "engine/immersed/bordered_preconditioner.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/pressure_enrichment.hpp"
#include "engine/immersed/surface_interpolation.hpp"

namespace engine {

struct ConstrainedSolution {
  Eigen::VectorXd state;        // fluid (u_x, u_y, p) per vertex
  Eigen::VectorXd multipliers;  // (λ_x, λ_y) per surface point [dyn/cm]
  double constraint_power = 0;  // λ . (K~ U): the power the fluid gives the surface, as the
                                // momentum equation tested with u contains it
  Eigen::VectorXd enriched_pressure;  // e, one per enriched vertex (empty without enrichment)
  EnergyCorrection energy_correction; // what e adds to the fluid's budget (pass to accept)
};

enum class AugmentedSolve { bordered, monolithic, adaptive };

// When prepare() factorises: if_needed — only without a usable factorisation (none yet, another
// size, other enriched unknowns); if_moved — also when the surface points differ from those of
// the last factorisation (monolithic; the bordered solve never refactorises for motion);
// always — the augmented matrix (monolithic) or the fluid block (bordered) afresh.
enum class Refactorise { if_needed, if_moved, always };

struct ConstrainedSolverCounts {
  long factorisations = 0;      // of the augmented matrix (monolithic) or the fluid block (bordered)
  long column_solves = 0;       // bordered: fluid solves for the Schur complement's columns
  long symbolic_analyses = 0;
  long krylov_solves = 0;       // GMRES solves (a fallback's direct solve is not one)
  long direct_solves = 0;       // monolithic: solves by the current LU (with iterative refinement)
  long krylov_iterations = 0;
  long krylov_fallbacks = 0;
  long monolithic_prepares = 0;      // adaptive: the prepares that chose the monolithic solve (the rest bordered)
  double factorisation_seconds = 0;  // factorisations (bordered: with the Schur complements)
  double solve_seconds = 0;          // direct, refined and Krylov solves
};

class ConstrainedSolver {
 public:
  explicit ConstrainedSolver(const LinearSolverParams& params = {}, AugmentedSolve method = AugmentedSolve::monolithic)
      : params_(params), method_(method) {}

  // Solves the augmented system for the fluid's current assembly.
  // enrichment: the pressure enrichment of this geometry and assembly, or nullptr (none).
  ConstrainedSolution solve(const FluidSolver& fluid, const SurfaceInterpolation& k,
                            const Eigen::VectorXd& surface_velocity, Refactorise refactorise,
                            const PressureEnrichment* enrichment = nullptr);

  // The same in pieces, for several right-hand sides on one geometry: build the augmented matrix
  // (and factorise it as `refactorise` says), solve for
  // [b; 0; U_Σ] stacked (rhs_of), split the solution. rhs_of with the enrichment adds its own
  // right-hand side (PressureEnrichment::fluid_rhs, enriched_rhs): pass it for the step's b, not
  // for a response to U_Σ alone.
  void prepare(const FluidSolver& fluid, const SurfaceInterpolation& k, Refactorise refactorise,
               const PressureEnrichment* enrichment = nullptr);
  Eigen::VectorXd rhs_of(const Eigen::VectorXd& fluid_rhs, const Eigen::VectorXd& surface_velocity,
                         const PressureEnrichment* enrichment = nullptr) const;
  // `sequence` names a kind of right-hand side (0: the step's, 1: the geometry-explicit unit
  // motion's); GMRES starts from the last solution of the same sequence (params.warm_start).
  Eigen::VectorXd solve_augmented(const Eigen::VectorXd& rhs, int sequence = 0);
  // The augmented system bordered by one scalar unknown s that drives it and answers it (the
  // geometry-explicit step's ω, where the structure answers the load affinely):
  //   A x − s g = rhs,   s − c . x = alpha.
  // GMRES on the bordered operator, preconditioned by eliminating s on the augmented
  // preconditioner P (one extra application, P^{-1} g, per call): one solve where the affine
  // split x0 + ω x1 takes two. s_scale, the expected size of s (with |alpha| as a floor), weighs
  // its row like the others, so that the tolerance holds s too; too small a scale overweighs the
  // row until its rounding alone breaks the tolerance. Returns x with s appended. Warm starts:
  // sequence 2.
  Eigen::VectorXd solve_augmented_with_scalar(const Eigen::VectorXd& rhs, const Eigen::VectorXd& g,
                                              const Eigen::VectorXd& c, double alpha, double s_scale);
  ConstrainedSolution split(const FluidSolver& fluid, const SurfaceInterpolation& k, const Eigen::VectorXd& x,
                            const PressureEnrichment* enrichment = nullptr) const;

  const ConstrainedSolverCounts& counts() const;
  AugmentedSolve active() const { return active_; }  // the last prepare's: bordered or monolithic
  // Drops the factors and the symbolic analysis: the next prepare() factorises afresh (see
  // FluidSolver::request_refactorisation).
  void request_refactorisation();

 private:
  void build(const FluidSolver& fluid, const SurfaceInterpolation& k, const PressureEnrichment* enrichment);
  // Solve in place: x holds the warm start (or is empty) on entry, the solution on return.
  void solve_bordered(const Eigen::VectorXd& rhs, Eigen::VectorXd& x);
  void solve_monolithic(const Eigen::VectorXd& rhs, Eigen::VectorXd& x);
  void precondition(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;  // by the current factors
  void refactorise_after_failure();  // GMRES did not converge: fresh factors for this matrix
  // GMRES from x (a warm start when it has b's size); if it fails, fresh factors
  // (refactorise_after_failure, then after_refresh) and once more from the same start. Throws
  // LinearSolverError naming `what` when that fails too.
  void gmres_or_refresh(const LinearOperator& op, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                        const Preconditioner& preconditioner, const char* what,
                        const std::function<void()>& after_refresh = {});
  std::array<Eigen::VectorXd, 3> last_solutions_;  // per sequence: the warm starts
  LinearSolverParams params_;
  AugmentedSolve method_;
  AugmentedSolve active_ = AugmentedSolve::monolithic;  // bordered or monolithic: the last prepare's
  std::vector<Point> last_points_;  // adaptive: the surface points of the last prepare (none after a refresh)
  bool border_is_current_ = false;  // adaptive: the bordered solve's fluid LU has followed the schedule
  BorderedPreconditioner border_;
  const SparseMatrix* fluid_matrix_ = nullptr;  // of the last prepare (bordered fallback)
  SparseMatrix augmented_;
  int fluid_size_ = 0;
  std::vector<int> factorised_enriched_vertices_;  // the border of the last factorisation
  std::vector<Point> factorised_points_;           // and its surface points
  std::vector<Point> prepared_points_;             // the surface points of the last prepare()
  UmfpackLu lu_;
  bool factorisation_is_current_ = false;
  mutable ConstrainedSolverCounts counts_;
};

// Total force sum_i λ_i and the counter-clockwise moment sum_i (x_i - C) x λ_i about C.
struct SurfaceLoad {
  Vector2 force = Vector2::Zero();
  double moment = 0.0;
};
SurfaceLoad surface_load(const SurfaceInterpolation& k, const Eigen::VectorXd& multipliers, const Point& centre);

}  // namespace engine
