#pragma once
// Parameters of the P1/P1 stabilised Navier–Stokes solver (SPEC §1–§2), CGS units.
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "engine/common/time_scheme.hpp"
#include "engine/mesh/mesh.hpp"

namespace engine {

enum class ViscousForm {
  symmetric,  // 2 eta D(u):D(v): the paper's form; natural condition sets the full traction sigma n
  gradient,   // eta grad u : grad v: "do-nothing" form; natural condition eta du/dn - p n
};

// How each step's linear system is solved. interval 1: a fresh LU factorisation every step.
// interval k > 1: factorise on steps 1, k+1, 2k+1, ... (tied to the step index; a checkpoint adds
// a refresh at the step after it, FluidSolver::request_refactorisation, so a restart reproduces the
// run bit for bit) and in between solve by GMRES preconditioned
// with the last factorisation, falling back to a fresh factorisation if GMRES does not converge.
struct LinearSolverParams {
  int refactorisation_interval = 10;  // measured 3.4x faster than 1 at equal results (docs/performance.md)
  // > 0, FSI steps with the bordered or the adaptive solve only: refactorise "by measured need" instead, when the
  // previous step's GMRES took more than this many iterations per solve, or when the
  // factorisation has served refactorisation_interval steps (then the most, counted from the last
  // factorisation rather than from step 1). 0: the step-index schedule above.
  int refactorise_above_iterations = 0;
  // > 0, FSI steps while the augmented LU serves (the monolithic solve, the adaptive one at rest):
  // refactorise "by cost" instead of on the step schedule, when the last step's GMRES iterations
  // reach the mean cost per step since the factorisation, counted in GMRES iterations with a
  // factorisation worth this many (docs/performance.md, "By cost"); refactorisation_interval
  // stays the most steps on one factorisation, and refactorise_above_iterations, when set, acts
  // too. The bordered solve's steps keep their rule (schedule or by need). 0: the step schedule.
  double refactorisation_cost = 0;
  double krylov_tolerance = 1e-12;  // on |b - A x| / |b|
  int max_krylov_iterations = 30;
  // The augmented solves start GMRES from the last solution of the same kind (the previous
  // coupling iteration's or step's), not from zero (docs/performance.md, "FSI step").
  bool warm_start = true;
};

// What the pressure stabilisation penalises (docs/numerics.md, "Pressure stabilisation"):
//   full       grad p itself (Brezzi–Pitkäranta): inconsistent, a linear pressure sees S != 0;
//   projected  grad p - xi, xi the lumped L2 projection of the previous step's grad p onto
//              continuous P1 (Codina & Blasco 1997, lagged): a smooth pressure sees S -> 0. The
//              matrix is the same; xi enters the continuity rows' right-hand side.
enum class PressureStabilisationForm { full, projected };

struct FluidParams {
  double rho = 1.0;    // density [g/cm^3]
  double eta = 0.03;   // dynamic viscosity [P = g/(cm s)]
  ViscousForm viscous_form = ViscousForm::symmetric;
  bool convection = true;  // Navier–Stokes (skew-symmetric Temam form) or Stokes
  bool supg = true;        // streamline-upwind Petrov–Galerkin stabilisation of convection
  // τ with the time scale 2/dt (the usual transient τ; the solution then depends on dt through τ,
  // at first order) or without it (τ of the steady problem) (docs/numerics.md, "Time schemes").
  bool supg_time_scale = true;
  TimeScheme time_scheme = TimeScheme::euler;
  // Brezzi–Pitkäranta pressure stabilisation S(p, q) = alpha sum_K h_K^2/eta (grad p, grad q)_K.
  double pressure_stabilisation = 0.01;
  PressureStabilisationForm pressure_stabilisation_form = PressureStabilisationForm::full;
  // A step whose max |u| exceeds this is a blow-up [cm/s] (1e4 cm/s = 100 m/s: not blood flow).
  double blowup_velocity = 1.0e4;
  LinearSolverParams linear_solver;
};

using Vector2 = Eigen::Vector2d;
using TimeFunction = std::function<double(double t)>;
using VectorField = std::function<Vector2(const Point& x, double t)>;

// sigma n = -p(t) n (pressure) plus an optional traction vector h(x, t) on the boundary tag.
struct TractionBoundary {
  TimeFunction pressure;      // may be empty (zero)
  VectorField traction;       // may be empty (zero)
  // Impose u . tangent = 0 (the normal traction stays natural): stabilises the paper's inlet
  // (SPEC §2 (3)). The tag's edges must then be axis-aligned.
  bool zero_tangential_velocity = false;
  // Add -rho/2 int min(u^n . n, 0) u^{n+1} . v: removes the kinetic energy that inflowing fluid
  // would bring in through the Temam form (SPEC §2 (2)); needed where flow reverses.
  bool backflow_stabilisation = false;
};

// u = g(x, t) (Dirichlet).
struct VelocityBoundary {
  VectorField velocity;
};

// u = 0.
struct NoSlipBoundary {};

// u . n = 0, zero tangential stress (the symmetry axis). The tag's edges must be axis-aligned.
struct SymmetryBoundary {};

using BoundaryCondition = std::variant<TractionBoundary, VelocityBoundary, NoSlipBoundary, SymmetryBoundary>;

struct BoundarySpec {
  std::string tag;
  BoundaryCondition condition;
};

// Checks rho, eta > 0, alpha >= 0, blow-up limit > 0; that every boundary tag of the mesh has
// exactly one condition and every condition names a tag of the mesh; axis-aligned constraints.
// Throws InvalidInput naming the parameter and value.
void validate(const FluidParams& params, const std::vector<BoundarySpec>& boundaries, const Mesh& mesh);

}  // namespace engine
