// Long: the body-fitted reference in steady Navier–Stokes at a fixed angle (issue 10, part 2):
// θ = 45°, p_in = 50 (jet Reynolds number ~ 100; at the paper's 500 Newton from Stokes does not
// converge, docs/validation.md), otherwise the fixed_leaflet_stokes.json geometry and the engine's
// channel conditions. Newton from Stokes through 4 continuation steps; ladder h = 1/8 .. 1/64;
// Richardson from the three finest levels. Asserted: Newton converges, the Temam energy identity
// P_in = P_visc + kinetic outflow + backflow dissipation at every level, the finest differences of
// Q, F_x and M below 0.2 % (the orders are printed: unstructured meshes, not asserted).
//
// Reproduce (6 minutes on the shared 2-core machine):
//   OPENBLAS_NUM_THREADS=1 build/tests/test_bodyfitted_navier_stokes_long
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/bodyfitted/body_fitted.hpp"

namespace {

using namespace engine::bodyfitted;

TEST(BodyFittedNavierStokes, SteadyLadderAt45Degrees) {
  std::vector<double> q, fx, m;
  std::printf("| h | vertices | unknowns | Newton | Q | F_x | F_y | M | P_visc | kinetic outflow |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : {8, 16, 32, 64}) {
    BodyFittedCase c;
    c.mesh.theta_deg = 45.0;
    c.mesh.h = 1.0 / n;
    c.convection = true;
    c.inlet_pressure = 50.0;
    c.continuation_steps = 4;
    const BodyFittedResult r = solve_body_fitted_fixed_leaflet(c);
    const BodyFittedLoads& l = r.loads;
    std::printf("| 1/%d | %d | %d | %d | %.6f | %.6f | %.6f | %.6f | %.5f | %.5f |\n", n, r.vertices, r.unknowns,
                r.newton_iterations, l.Q, l.F_x, l.F_y, l.M, l.P_visc, l.P_kinetic);
    std::fflush(stdout);
    EXPECT_NEAR(l.P_in, l.P_visc + l.P_kinetic + l.D_backflow, 1e-7 * l.P_in);
    EXPECT_NEAR(l.Q, l.Q_out, 1e-9 * l.Q);
    q.push_back(l.Q);
    fx.push_back(l.F_x);
    m.push_back(l.M);
  }
  for (const auto& [name, f] : {std::pair{"Q", q}, std::pair{"F_x", fx}, std::pair{"M", m}}) {
    const Extrapolation e = richardson(f);
    std::printf("%s: finest difference %.2e relative; Richardson %.6f (order %.2f, coarser %.2f, GCI %.1e)\n", name,
                std::abs(f[3] - f[2]) / std::abs(f[3]), e.value, e.order, e.coarse_order, e.uncertainty);
    EXPECT_LT(std::abs(f[3] - f[2]), 2e-3 * std::abs(f[3])) << name;
  }
}

}  // namespace
