#pragma once
// The body-fitted reference of the fixed leaflet (issue 10, part 2): the
// paper's half channel with the leaflet as a slit of a Gmsh mesh graded towards
// the tip, P2/P1 Taylor–Hood, Newton for Navier–Stokes, loads by the residual
// (reaction) method. Steady Stokes, steady Navier–Stokes and unsteady
// Navier–Stokes (backward Euler or BDF2, the SPEC §2 semi-implicit step or
// fully implicit) at a fixed angle. The truth the embedded method is held to
// (docs/validation.md).
#include <functional>
#include <vector>

#include "engine/bodyfitted/slit_mesh.hpp"
#include "engine/bodyfitted/taylor_hood.hpp"
#include "engine/common/time_scheme.hpp"

namespace engine::bodyfitted {

struct BodyFittedCase {
  SlitMeshParams mesh;  // channel, leaflet (hinge, length, angle) and mesh size
  double rho = 1.0, eta = 0.03;
  bool symmetric = true;                           // 2 eta D(u):D(v) (the paper's form) or the gradient form
  bool convection = false;                         // Stokes or Navier–Stokes (Temam form)
  double inlet_pressure = 500.0;                   // steady p_in [dyn/cm^2]
  std::function<double(double)> inlet_pressure_t;  // unsteady p_in(t); empty: inlet_pressure
  double outlet_pressure = 0.0;
  bool inlet_zero_tangential = true;  // u_y = 0 on the inlet (the engine's default, SPEC §2 (3))
  bool outlet_backflow = true;        // -rho/2 int min(u.n, 0) u.v on the outlet (SPEC §2 (2))
  // Steady Navier–Stokes: Newton from Stokes through this many inlet-pressure
  // continuation steps.
  int continuation_steps = 1;
  // Unsteady (t_end > 0): from rest, dt, backward Euler or BDF2 (the engine's schemes: BDF2's
  // first step is an Euler step, its lagged convection advected by 2 u^n - u^{n-1});
  // semi_implicit = the SPEC's step (convection rho (w . grad) u^{n+1}, one linear solve per
  // step), else Newton per step.
  double t_end = 0.0;
  double dt = 1e-3;
  TimeScheme time_scheme = TimeScheme::euler;
  bool semi_implicit = true;
  // Unsteady: the Newton updates by GMRES on the LU of an earlier step, refactorised by cost
  // (TaylorHood's FactorisationReuse; factorisation_cost 0: a fresh LU every solve, as the steady
  // solves always do). 10: the fastest of 10, 20, 40 at h = 1/32 and 1/64, 0.70 and 0.66 of the
  // fresh LU's step (bench/reference_step, docs/performance.md "The body-fitted reference's step").
  FactorisationReuse reuse{.factorisation_cost = 10};
  double newton_tolerance = 1e-10;  // on the free residual, relative to the data's
  int newton_max_iterations = 25;
};

// Loads of one state, by the residual (reaction) method on the leaflet's
// velocity nodes (both faces and the tip; the two hinge nodes, which belong to
// the wall too, are left out).
struct BodyFittedLoads {
  double t = 0;
  double Q = 0;             // flow rate through the inlet (half channel) [cm^2/s]
  double Q_out = 0;         // through the outlet (equal to Q in a steady state: discrete mass)
  double P_visc = 0;        // int 2 eta D(u):D(u) [erg/(s cm)]
  double P_in = 0;          // work of the inlet traction
  double P_kinetic = 0;     // Navier–Stokes: rho/2 int (u.n)|u|^2 over inlet + outlet (net kinetic outflow)
  double D_backflow = 0;    // Navier–Stokes: the outlet backflow term's dissipation
  // Steady: P_in = P_visc + P_kinetic + D_backflow exactly (the momentum equation tested with u).
  double F_x = 0, F_y = 0;  // force of the fluid on the leaflet [dyn/cm]
  double M = 0;             // its counter-clockwise moment about the hinge
  // The same loads by integrating the discrete traction over the two faces
  // (comparison only).
  double F_x_traction = 0, F_y_traction = 0, M_traction = 0;
};

struct BodyFittedResult {
  BodyFittedLoads loads;                 // final (steady) state
  std::vector<BodyFittedLoads> history;  // unsteady: every step
  int vertices = 0, nodes = 0, unknowns = 0, triangles = 0;
  double smallest_edge = 0;   // at the tip
  int newton_iterations = 0;  // steady: total; unsteady: max per step
  double newton_residual = 0;
  double seconds_mesh = 0, seconds_solve = 0;
  LinearSolveCounts linear;  // the linear solves' counts and times
};

// Throws InvalidInput, MeshError, LinearSolverError, or Error (Newton not
// converged).
BodyFittedResult solve_body_fitted_fixed_leaflet(const BodyFittedCase& c);

// Richardson extrapolation of a ladder f[0..n) at a constant refinement ratio
// (coarse to fine).
struct Extrapolation {
  bool asymptotic = false;  // the three finest differences are monotone with ratio > 1
  double order = 0;         // observed, from the three finest levels
  double coarse_order = 0;  // from the next triple (NaN when fewer than four
                            // levels or not monotone)
  bool confirmed = false;   // |order - coarse_order| <= 0.5
  double value = 0;         // f_n + (f_n - f_{n-1}) / (ratio^order - 1)
  double uncertainty = 0;   // relative: GCI of the finest level, 1.25 |f_n -
                            // f_{n-1}| / (ratio^p - 1) / |f_n|
  // The two finest differences are below `noise` |f_n|: the ladder has converged past what the
  // non-nested meshes resolve (their differences are perturbation noise, no order is defined);
  // value = f_n, uncertainty = the largest of those two differences relative to |f_n|.
  bool at_noise = false;
};
Extrapolation richardson(const std::vector<double>& f, double ratio = 2.0, double noise = 1e-6);

}  // namespace engine::bodyfitted
