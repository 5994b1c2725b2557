#pragma once
// The steady Stokes flow past a structure at rest (a fixed leaflet, SPEC §1's verification
// case): one constrained solve of the steady system with u = 0 on the surface (with the projected
// pressure stabilisation, solves until its lagged projection settles), accepted as the fluid's state so that its energy budget, probes and snapshots apply as after a time step.
#include <Eigen/Core>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/immersed/constrained_solver.hpp"
#include "engine/immersed/surface_interpolation.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/structure/structure.hpp"

namespace engine {

struct SteadyValveSolution {
  SurfaceInterpolation interpolation;  // the multiplier points and their P1 weights
  Eigen::VectorXd multipliers;         // λ (2 per point) [dyn/cm]
  SurfaceLoad load;                    // about params.moment_centre
  double multiplier_conditioning = 0;  // cond(K_f K_f^T)
  int enriched_unknowns = 0;           // pressure enrichment (FsiParams::enrichment)
  int projection_iterations = 1;       // solves until the projected pressure stabilisation settled
};

// Throws InvalidInput when the fluid has convection on (the steady solve is Stokes only) or the
// structure responds to loads (only a structure at rest has a steady state here); what the
// surface checks throw (EmbeddedSurfaceError).
SteadyValveSolution solve_steady_valve(FluidSolver& fluid, const Structure& structure, const FsiParams& params);

}  // namespace engine
