// Long: the body-fitted reference of the fixed leaflet in steady Stokes (issue 10, part 2) and the
// embedded method held against it. protocols/fixed_leaflet_stokes.json geometry: channel 6 x 1,
// hinge (2, 1), L = 0.8, theta = 10, 20, 45, 90 degrees, p_in = 500, symmetric form, u_y = 0 on
// the inlet. Body-fitted: Gmsh slit mesh graded towards the tip, P2/P1, reaction loads, ladder
// h = 1/8 .. 1/128 (size along the leaflet; 2h far away). Richardson from the three finest levels;
// the order must be confirmed by the next coarser triple (within 0.5) and the GCI uncertainty of the
// finest level must be at most 0.2 % (asserted). Then the embedded method (P1/P1 Brezzi–Pitkäranta,
// Dirac multipliers, tests/support/fixed_leaflet.hpp) at h = 1/16, 1/32, 1/64 against it, with the
// paper's continuous pressure and with the Heaviside-enriched one.
//
// Reproduce (about 6 minutes on one core): OPENBLAS_NUM_THREADS=1 build/tests/test_bodyfitted_reference_long
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/bodyfitted/body_fitted.hpp"
#include "support/fixed_leaflet.hpp"

namespace {

using namespace engine::bodyfitted;

constexpr std::array<double, 4> kAngles{10.0, 20.0, 45.0, 90.0};
constexpr std::array<int, 5> kLevels{8, 16, 32, 64, 128};

struct Reference {
  double Q = 0, M = 0, F_x = 0, F_y = 0, P_visc = 0;
};

std::array<Reference, 4> g_reference;

void print_extrapolation(const char* name, const std::vector<double>& f, double& value) {
  const Extrapolation e = richardson(f);
  std::printf("  %-6s", name);
  for (double x : f) std::printf(" %12.6f", x);
  if (e.at_noise) {
    std::printf("  -> %.6f (converged: the two finest differences below 1e-6 relative, %.1e)\n", e.value,
                e.uncertainty);
    value = e.value;
    return;
  }
  if (!e.asymptotic) {
    std::printf("  not asymptotic\n");
    ADD_FAILURE() << name << " is not asymptotic";
    value = f.back();
    return;
  }
  std::printf("  -> %.6f (order %.2f, coarser %.2f%s, GCI %.4f %%)\n", e.value, e.order, e.coarse_order,
              e.confirmed ? "" : " NOT CONFIRMED", 100 * e.uncertainty);
  value = e.value;
  EXPECT_TRUE(e.confirmed) << name;
  EXPECT_LE(e.uncertainty, 2e-3) << name;
}

void embedded_against_reference();

// One test (ctest runs each test in its own process): the ladder, then the embedded method against it.
TEST(BodyFittedReference, StokesLadderAndEmbeddedGap) {
  for (std::size_t a = 0; a < kAngles.size(); ++a) {
    std::vector<double> q, m, fx, fy, pv;
    std::printf("theta = %g deg\n  level  vertices  unknowns  tip edge   Q            P_visc       F_x          F_y         "
                "  M            F_x(traction) M(traction)  mesh+solve s\n",
                kAngles[a]);
    for (int n : kLevels) {
      BodyFittedCase c;
      c.mesh.theta_deg = kAngles[a];
      c.mesh.h = 1.0 / n;
      const BodyFittedResult r = solve_body_fitted_fixed_leaflet(c);
      const BodyFittedLoads& l = r.loads;
      std::printf("  1/%-4d %8d %9d  %.2e  %.6f  %.4f  %.6f  %.6f  %.6f  %.5f  %.5f  %.1f\n", n, r.vertices, r.unknowns,
                  r.smallest_edge, l.Q, l.P_visc, l.F_x, l.F_y, l.M, l.F_x_traction, l.M_traction,
                  r.seconds_mesh + r.seconds_solve);
      EXPECT_NEAR(l.P_in, l.P_visc, 1e-9 * l.P_visc);  // p_in Q = P_visc (steady Stokes)
      EXPECT_NEAR(l.Q, l.Q_out, 1e-9 * l.Q);
      q.push_back(l.Q);
      m.push_back(l.M);
      fx.push_back(l.F_x);
      fy.push_back(l.F_y);
      pv.push_back(l.P_visc);
    }
    Reference& ref = g_reference[a];
    print_extrapolation("Q", q, ref.Q);
    print_extrapolation("P_visc", pv, ref.P_visc);
    print_extrapolation("F_x", fx, ref.F_x);
    print_extrapolation("M", m, ref.M);
    if (kAngles[a] != 90.0) {
      print_extrapolation("F_y", fy, ref.F_y);
    } else {
      ref.F_y = fy.back();  // zero up to the mesh (|F_y| < 1e-4 |F_x|)
      EXPECT_LT(std::abs(fy.back()), 1e-4 * fx.back());
    }
    std::fflush(stdout);
  }
  embedded_against_reference();
}

// The embedded method at h = 1/16, 1/32, 1/64 against the reference: one table.
void embedded_against_reference() {
  std::printf("| θ | pressure | h | Q | gap | M | gap | F_x | gap | leakage S/(p_in Q) |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t a = 0; a < kAngles.size(); ++a) {
    const Reference& ref = g_reference[a];
    std::printf("| %g° | body-fitted | reference | %.3f | | %.3f | | %.3f | | |\n", kAngles[a], ref.Q, ref.M, ref.F_x);
    for (const engine::PressureJump jump : {engine::PressureJump::none, engine::PressureJump::heaviside})
      for (int n : {16, 32, 64}) {
        const test_support::FixedLeafletResult e =
            test_support::fixed_leaflet_stokes(1.0 / n, kAngles[a], 1.5, 500.0, engine::EnrichmentParams{jump});
        auto gap = [](double x, double r) { return 100.0 * (x - r) / std::abs(r); };
        std::printf("| %g° | %s | 1/%d | %.3f | %+.2f %% | %.3f | %+.2f %% | %.3f | %+.2f %% | %.2f %% |\n", kAngles[a],
                    jump == engine::PressureJump::none ? "paper (P1)" : "enriched", n, e.flow_rate,
                    gap(e.flow_rate, ref.Q), e.moment, gap(e.moment, ref.M), e.force.x(), gap(e.force.x(), ref.F_x),
                    100 * e.stabilisation / (500.0 * e.flow_rate));
        std::fflush(stdout);
      }
  }
  std::fflush(stdout);
}

}  // namespace
