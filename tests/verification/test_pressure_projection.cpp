// The projected pressure stabilisation (FluidParams::pressure_stabilisation_form = projected,
// docs/numerics.md "Pressure stabilisation"): S(p, q) = c (grad p - xi, grad q) with xi the lumped
// projection of the previous iterate's pressure gradient onto continuous P1. What it must do:
//   - vanish on a smooth pressure where the full Brezzi–Pitkäranta term does not (Poiseuille: a
//     linear pressure), and so make the steady solution more accurate;
//   - keep the energy identity exact step by step, with S named as c (grad p - xi, grad p);
//   - take a much smaller share of the dissipation in the paper's pulsed tube.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "support/poiseuille.hpp"
#include "support/protocol_time_defaults.hpp"

using namespace engine;

namespace {

// Steady Stokes Poiseuille flow, gradient form under pressure tractions (the exact pressure is linear).
test_support::Solution steady_poiseuille(PressureStabilisationForm form, double h) {
  test_support::PoiseuilleCase c;
  c.fluid.convection = false;
  c.fluid.viscous_form = ViscousForm::gradient;
  c.fluid.pressure_stabilisation_form = form;
  return test_support::solve(c, h);
}

}  // namespace

// Steady Stokes Poiseuille flow (gradient form, pressure tractions: the exact pressure is linear).
// The full form penalises the imposed gradient itself, S/P_visc = O(h^2); the projected one only
// its deviation from a continuous field. Measured: S/P_visc 9.16e-4 against 1.83e-5 at h = 1/8,
// 2.32e-4 against 2.31e-6 at 1/16 (orders 2.0 and 3.0), 15-16 iterations of the lag to 1e-12.
// Bounds: a 20-fold smaller share (50 and 100 measured) and an order above 2.5 (3.0 measured).
TEST(PressureProjection, PoiseuilleSeesAlmostNoStabilisationAndASmallerError) {
  std::vector<double> shares;
  for (double h : {1.0 / 8, 1.0 / 16}) {
    const test_support::Solution full = steady_poiseuille(PressureStabilisationForm::full, h);
    const test_support::Solution projected = steady_poiseuille(PressureStabilisationForm::projected, h);
    std::printf("h = 1/%g: S/P_visc full %.3e, projected %.3e (%d iterations); L2 error full %.4e, projected %.4e; "
                "max |p - p_exact| full %.3e, projected %.3e\n",
                1 / h, full.stabilisation_share, projected.stabilisation_share, projected.iterations,
                full.l2_error, projected.l2_error, full.max_pressure_error,
                projected.max_pressure_error);
    EXPECT_LT(std::abs(projected.stabilisation_share), full.stabilisation_share / 20) << "h = " << h;
    EXPECT_LT(projected.l2_error, full.l2_error) << "h = " << h;
    EXPECT_LT(projected.max_pressure_error, full.max_pressure_error) << "h = " << h;
    EXPECT_GT(projected.iterations, 1);  // the lag is iterated out, not ignored
    // The Stokes matrix is the same at every iterate: one factorisation, every solve direct.
    EXPECT_EQ(projected.factorisations, 1);
    EXPECT_EQ(projected.direct_solves, projected.iterations);
    shares.push_back(std::abs(projected.stabilisation_share));
  }
  EXPECT_GT(std::log2(shares[0] / shares[1]), 2.5);
}

// The paper's tube without a valve over its first cycle (h = 1/16, dt = 1e-3, a protocol's BDF2
// and steady τ): the identity closes every step to the tolerance of test_energy_identity (1e-8
// P_visc, room for UMFPACK's conditioning), mass is conserved (the continuity rows still sum to
// (1, div u): c (grad p - xi, grad 1) = 0), and S's share of the dissipation falls from 30.2 % (full)
// to 0.053 % (measured); the bound asks for a tenfold fall.
TEST(PressureProjection, ThePaperTubeClosesItsEnergyIdentityWithASmallStabilisation) {
  ChannelMeshParams mp;
  mp.h = 1.0 / 16;
  const Mesh mesh = make_half_channel(mp);
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  double share[2] = {0, 0};
  for (const auto form : {PressureStabilisationForm::full, PressureStabilisationForm::projected}) {
    FluidParams fluid;
    const test_support::ProtocolTimeDefaults defaults = test_support::protocol_time_defaults();
    fluid.time_scheme = defaults.scheme;
    fluid.supg_time_scale = defaults.supg_time_scale;
    fluid.pressure_stabilisation_form = form;
    FluidSolver solver(mesh, fluid, channel_boundaries(bc));
    const double dt = 1e-3;
    double viscous = 0, stabilisation = 0, worst = 0;
    for (long n = 1; n <= 800; ++n) {
      const auto& e = solver.step(n * dt, dt);
      ASSERT_LE(std::abs(e.residual()), 1e-8 * e.viscous_dissipation) << "step " << n;
      worst = std::max(worst, std::abs(e.residual()) / e.viscous_dissipation);
      const double q_in = -e.boundary("inlet")->flow_rate, q_out = e.boundary("outlet")->flow_rate;
      ASSERT_LE(std::abs(q_in - q_out), 1e-9 * std::max(std::abs(q_in), 1.0)) << "step " << n;
      viscous += dt * e.viscous_dissipation;
      stabilisation += dt * e.pressure_stabilisation;
    }
    const bool projected = form == PressureStabilisationForm::projected;
    share[projected] = stabilisation / viscous;
    std::printf("%s: int S / int P_visc over the first cycle %.3e, worst |P_num|/P_visc %.2e\n",
                projected ? "projected" : "full", share[projected], worst);
  }
  EXPECT_LT(share[1], 0.1 * share[0]);
}
