// The BDF2 time scheme of the fluid (FluidParams::time_scheme, docs/numerics.md "Time schemes"):
// second order in time, its energy identity closed with the history energy named, its start
// and restart rules.
#include <gtest/gtest.h>

#include <complex>
#include <cstdio>
#include <numbers>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "support/fem_norms.hpp"
#include "support/paper_fsi.hpp"

using namespace engine;

namespace {

// Oscillatory channel flow (test_womersley.cpp): -dp/dx = cos(2 pi t), half channel, gradient form.
constexpr double kOmega = 2.0 * std::numbers::pi;

Vector2 womersley(const Point& x, double t) {
  using C = std::complex<double>;
  const C lambda = std::sqrt(kOmega) * std::sqrt(C(0.0, 1.0));
  const C u = 1.0 / (C(0.0, 1.0) * kOmega) * (1.0 - std::cosh(lambda * x.y()) / std::cosh(lambda)) *
              std::exp(C(0.0, kOmega * t));
  return {u.real(), 0.0};
}

struct Womersley {
  Mesh mesh;
  explicit Womersley(double h) {
    ChannelMeshParams mp;
    mp.length = 1.0;
    mp.h = h;
    mesh = make_half_channel(mp);
  }
  // The state after one period with n steps, from the analytic state at t = 0.
  Eigen::VectorXd run(int n, TimeScheme scheme) const {
    FluidParams fluid;
    fluid.eta = 1.0;
    fluid.viscous_form = ViscousForm::gradient;
    fluid.time_scheme = scheme;
    TractionBoundary inlet, outlet;
    inlet.pressure = [](double t) { return std::cos(kOmega * t); };
    FluidSolver solver(mesh, fluid, {{"inlet", inlet}, {"outlet", outlet}, {"wall", NoSlipBoundary{}}, {"axis", SymmetryBoundary{}}});
    solver.set_velocity([](const Point& x) { return womersley(x, 0.0); }, 0.0);
    for (int k = 1; k <= n; ++k) solver.step(static_cast<double>(k) / n, 1.0 / n);
    return solver.state();
  }
};

// Relative L2 velocity difference of two states on one mesh.
double velocity_difference(const Mesh& mesh, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd d = a - b;
  for (int v = 0; v < mesh.num_vertices(); ++v) d[dof::index(v, dof::p)] = 0.0;
  Eigen::VectorXd b_only = b;
  for (int v = 0; v < mesh.num_vertices(); ++v) b_only[dof::index(v, dof::p)] = 0.0;
  return d.norm() / b_only.norm();
}

}  // namespace

TEST(Bdf2, IsSecondOrderInTimeWhereEulerIsFirst) {
  // The time error alone: one mesh (h = 1/16), dt = T/20, T/40, T/80 against T/640 of the same
  // scheme (its own time error there is 64x (BDF2) or 8x (Euler) below that of T/80, so it biases
  // the last order by under 0.1). Orders 1 and 2 expected; margins 0.2 both sides.
  const Womersley w(1.0 / 16);
  for (const TimeScheme scheme : {TimeScheme::euler, TimeScheme::bdf2}) {
    const Eigen::VectorXd reference = w.run(640, scheme);
    std::vector<double> errors;
    for (int n : {20, 40, 80}) errors.push_back(velocity_difference(w.mesh, w.run(n, scheme), reference));
    const double order_1 = test_support::observed_order(errors[0], errors[1]);
    const double order_2 = test_support::observed_order(errors[1], errors[2]);
    const bool bdf2 = scheme == TimeScheme::bdf2;
    std::printf("%s: errors %.3e %.3e %.3e at dt = T/20, T/40, T/80; orders %.2f %.2f\n", bdf2 ? "BDF2" : "Euler",
                errors[0], errors[1], errors[2], order_1, order_2);
    const double expected = bdf2 ? 2.0 : 1.0;
    EXPECT_NEAR(order_2, expected, 0.2);
    EXPECT_NEAR(order_1, expected, 0.3);  // the coarsest pair: dt = T/20 is far from asymptotic
  }
  // And against the analytic profile at dt = T/80 BDF2 is the more accurate by far.
  const auto exact = [](const Point& x) { return womersley(x, 1.0); };
  const double euler = test_support::velocity_l2_error(w.mesh, w.run(80, TimeScheme::euler), exact);
  const double bdf2 = test_support::velocity_l2_error(w.mesh, w.run(80, TimeScheme::bdf2), exact);
  std::printf("against the analytic profile, dt = T/80: Euler %.3e, BDF2 %.3e\n", euler, bdf2);
  EXPECT_LT(bdf2, 0.25 * euler);
}

TEST(Bdf2, StartsAndRestartsWithAnEulerStep) {
  ChannelMeshParams mp;
  mp.h = 1.0 / 8;
  const Mesh mesh = make_half_channel(mp);
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  FluidParams euler_params, bdf2_params;
  bdf2_params.time_scheme = TimeScheme::bdf2;
  FluidSolver euler(mesh, euler_params, channel_boundaries(bc)), bdf2(mesh, bdf2_params, channel_boundaries(bc));
  // The first step has no u^{n-1}: an Euler step, bit for bit.
  euler.step(1e-3, 1e-3);
  bdf2.step(1e-3, 1e-3);
  EXPECT_FALSE(bdf2.assembled_second_order());
  EXPECT_EQ(bdf2.state(), euler.state());
  bdf2.step(2e-3, 1e-3);
  EXPECT_TRUE(bdf2.assembled_second_order());
  // A new dt: no history at that dt, so an Euler step again; then BDF2 at the new dt.
  bdf2.step(2.5e-3, 5e-4);
  EXPECT_FALSE(bdf2.assembled_second_order());
  bdf2.step(3e-3, 5e-4);
  EXPECT_TRUE(bdf2.assembled_second_order());
  // A state set from outside has no history either.
  bdf2.set_state(bdf2.state(), bdf2.time());
  bdf2.step(3.5e-3, 5e-4);
  EXPECT_FALSE(bdf2.assembled_second_order());
}

TEST(Bdf2, CheckpointCarriesTheHistoryBitForBit) {
  ChannelMeshParams mp;
  mp.h = 1.0 / 8;
  const Mesh mesh = make_half_channel(mp);
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  FluidParams params;
  params.time_scheme = TimeScheme::bdf2;
  params.linear_solver.refactorisation_interval = 1;  // the factors are not in the checkpoint
  FluidSolver run(mesh, params, channel_boundaries(bc));
  for (long n = 1; n <= 20; ++n) run.step(n * 1e-3, 1e-3);
  const std::vector<double> saved = run.checkpoint_data();
  EXPECT_EQ(saved.size(), 2 * run.state().size() + 3);
  for (long n = 21; n <= 40; ++n) run.step(n * 1e-3, 1e-3);

  FluidSolver restarted(mesh, params, channel_boundaries(bc));
  restarted.restore_checkpoint_data(saved);
  restarted.step(21e-3, 1e-3);
  EXPECT_TRUE(restarted.assembled_second_order()) << "the restart continues with BDF2, not with an Euler step";
  for (long n = 22; n <= 40; ++n) restarted.step(n * 1e-3, 1e-3);
  EXPECT_EQ(restarted.state(), run.state());

  // An Euler checkpoint is refused with the size named (it lacks the history).
  FluidSolver euler(mesh, FluidParams{}, channel_boundaries(bc));
  const std::vector<double> euler_data = euler.checkpoint_data();
  EXPECT_THROW(restarted.restore_checkpoint_data(euler_data), InvalidInput);
}

TEST(Bdf2, EnergyIdentityClosesInThePaperTube) {
  // One cycle of the paper's tube at h = 1/16, dt = 1e-3: P_num with the history energy named
  // closes to the solver precision (1e-8 P_visc, as with Euler: test_energy_identity.cpp), and
  // the scheme dissipates far less than Euler in time (D_time is O(dt^3) against O(dt)).
  ChannelMeshParams mp;
  mp.h = 1.0 / 16;
  const Mesh mesh = make_half_channel(mp);
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  std::array<double, 2> time_dissipation{}, viscous{}, history{};
  for (const TimeScheme scheme : {TimeScheme::euler, TimeScheme::bdf2}) {
    FluidParams fluid;
    fluid.time_scheme = scheme;
    FluidSolver solver(mesh, fluid, channel_boundaries(bc));
    const int k = scheme == TimeScheme::bdf2 ? 1 : 0;
    double worst = 0.0;
    for (long n = 1; n <= 800; ++n) {
      const double dt = 1e-3;
      const auto& e = solver.step(n * dt, dt);
      ASSERT_LE(std::abs(e.residual()), 1e-8 * e.viscous_dissipation) << "step " << n;
      ASSERT_GE(e.time_dissipation, 0.0);
      worst = std::max(worst, std::abs(e.residual()) / e.viscous_dissipation);
      time_dissipation[k] += dt * e.time_dissipation;
      viscous[k] += dt * e.viscous_dissipation;
      history[k] += dt * e.history_energy_rate;
    }
    std::printf("%s: worst |P_num|/P_visc %.2e; int P_visc %.4e, int D_time %.4e (%.3f %%), int dE_h/dt %.3e\n",
                k ? "BDF2" : "Euler", worst, viscous[k], time_dissipation[k], 100 * time_dissipation[k] / viscous[k],
                history[k]);
  }
  EXPECT_EQ(history[0], 0.0);
  // Euler's time dissipation over the cycle is a few % of P_visc here; BDF2's is O(dt^2) smaller
  // relative to it. 0.05 leaves room (measured in the printout above).
  EXPECT_LT(time_dissipation[1], 0.05 * time_dissipation[0]);
  // The viscous dissipation of the two schemes agrees to their time error (a few %).
  EXPECT_NEAR(viscous[1] / viscous[0], 1.0, 0.05);
}

TEST(Bdf2, EnergyIdentityClosesWithTheEnrichedValve) {
  // The paper's Test 1 (enriched pressure, implicit coupling) over its opening, BDF2: the fluid
  // budget, whose enriched SUPG and reaction terms use BDF2's advecting velocity, closes.
  test_support::PaperFsiOptions o;
  o.t_end = 0.3;
  o.time_scheme = TimeScheme::bdf2;
  const auto samples = test_support::run_paper_fsi(o);
  double worst = 0.0;
  for (const auto& s : samples) worst = std::max(worst, s.residual_ratio);
  std::printf("BDF2 Test 1, t in [0, 0.3]: worst |P_num|/P_visc %.2e, theta(0.3) = %.2f deg\n", worst,
              samples.back().theta_deg);
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(samples.back().theta_deg, 60.0) << "the leaflet opened";
}
