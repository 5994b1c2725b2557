// Discrete energy identity of SPEC §3 and discrete mass conservation, step by step.
// P_num = P_in - P_out - dE_k/dt - P_visc - D_stab - D_backflow - D_time vanishes when the
// momentum equation is tested with v = u^{n+1}: it checks the bookkeeping, not the physics.
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "support/protocol_time_defaults.hpp"

using namespace engine;

namespace {

struct CycleTotals {
  double viscous = 0, time = 0, pressure_stab = 0, supg = 0, backflow = 0;
};

}  // namespace

class EnergyIdentityPaperTube : public ::testing::TestWithParam<std::tuple<int, bool>> {};

// Parameters: the refactorisation interval (1: direct solve every step; 10: GMRES preconditioned
// by the LU of every 10th step, tolerance 1e-12), and the time scheme: the engine's default
// (false: Euler, the transient SUPG τ) or a protocol's (true: BDF2, the steady τ; its history
// energy is named in P_num).
INSTANTIATE_TEST_SUITE_P(RefactorisationIntervalAndScheme, EnergyIdentityPaperTube,
                         ::testing::Combine(::testing::Values(1, 10), ::testing::Bool()));

TEST_P(EnergyIdentityPaperTube, ClosesEveryStepOverOneCycle) {
  ChannelMeshParams mp;
  mp.h = 1.0 / 16;
  const Mesh mesh = make_half_channel(mp);
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  FluidParams fluid;
  fluid.linear_solver.refactorisation_interval = std::get<0>(GetParam());
  if (std::get<1>(GetParam())) {
    const test_support::ProtocolTimeDefaults defaults = test_support::protocol_time_defaults();
    fluid.time_scheme = defaults.scheme;
    fluid.supg_time_scale = defaults.supg_time_scale;
  }
  FluidSolver solver(mesh, fluid, channel_boundaries(bc));
  const double dt = 1e-3;
  CycleTotals total;
  double worst_ratio = 0.0, worst_mass = 0.0;
  for (long n = 1; n <= 800; ++n) {
    const auto& e = solver.step(n * dt, dt);
    // 1e-8 P_visc (SPEC §3): the terms are O(1e3) and cancel to O(1e-12) relative in double
    // precision after a direct solve; 1e-8 leaves room for UMFPACK's conditioning.
    ASSERT_LE(std::abs(e.residual()), 1e-8 * e.viscous_dissipation) << "step " << n;
    worst_ratio = std::max(worst_ratio, std::abs(e.residual()) / e.viscous_dissipation);
    // Mass: (1, div u) = 0 exactly (S(p, 1) = 0), so Q_in = Q_out to solver precision.
    const double q_in = -e.boundary("inlet")->flow_rate, q_out = e.boundary("outlet")->flow_rate;
    worst_mass = std::max(worst_mass, std::abs(q_in - q_out) / std::max(std::abs(q_in), 1e-300));
    ASSERT_LE(std::abs(q_in - q_out), 1e-9 * std::max(std::abs(q_in), 1.0)) << "step " << n;
    total.viscous += dt * e.viscous_dissipation;
    total.time += dt * e.time_dissipation;
    total.pressure_stab += dt * e.pressure_stabilisation;
    total.supg += dt * e.supg_work;
    total.backflow += dt * e.backflow_dissipation();
  }
  std::printf("worst |P_num|/P_visc = %.2e, worst |Q_in - Q_out|/|Q_in| = %.2e\n", worst_ratio, worst_mass);
  std::printf("cycle [0, 0.8], h = 1/16, dt = 1e-3: int P_visc = %.4e, D_time %.4e (%.1f%%), S(p,p) %.4e (%.1f%%), "
              "SUPG %.4e (%.1f%%), D_backflow %.4e (%.1f%%)\n",
              total.viscous, total.time, 100 * total.time / total.viscous, total.pressure_stab,
              100 * total.pressure_stab / total.viscous, total.supg, 100 * total.supg / total.viscous, total.backflow,
              100 * total.backflow / total.viscous);
}

TEST(EnergyIdentity, VelocityInletReactionPowerClosesTheBalance) {
  // A prescribed-velocity inlet does work through its reaction forces; the budget must count it.
  RectangleMeshParams mp;
  mp.x1 = 2.0;
  mp.h = 1.0 / 8;
  const Mesh mesh = make_rectangle(mp);
  VelocityBoundary inlet{[](const Point& x, double t) {
    return Vector2(4.0 * x.y() * (1 - x.y()) * std::min(1.0, 10 * t), 0.0);
  }};
  TractionBoundary outlet;
  outlet.backflow_stabilisation = true;
  FluidParams fluid;
  fluid.eta = 0.01;
  FluidSolver solver(mesh, fluid,
                     {{"left", inlet}, {"right", outlet}, {"bottom", NoSlipBoundary{}}, {"top", NoSlipBoundary{}}});
  for (long n = 1; n <= 50; ++n) {
    const auto& e = solver.step(n * 0.01, 0.01);
    EXPECT_GT(e.boundary("left")->reaction_power, 0.0) << "the inlet pushes the fluid";
    ASSERT_LE(std::abs(e.residual()), 1e-8 * e.viscous_dissipation) << "step " << n;
  }
}
