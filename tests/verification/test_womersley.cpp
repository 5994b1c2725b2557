// Oscillatory pressure-driven flow in a plane channel (Womersley-type, INDICES-REFERENCE B2):
// -dp/dx = A cos(omega t) on -1 < y < 1 (half channel: axis y = 0, wall y = 1),
// u(y, t) = Re{ A/(i rho omega) [1 - cosh(lambda y)/cosh(lambda)] e^{i omega t} }, lambda = alpha sqrt(i),
// alpha = sqrt(omega/nu). Gradient form under pure pressure tractions (exact for this flow),
// started from the analytic state.
#include <gtest/gtest.h>

#include <complex>
#include <cstdio>
#include <numbers>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "support/fem_norms.hpp"

using namespace engine;

namespace {

constexpr double rho = 1.0, eta = 1.0, omega = 2.0 * std::numbers::pi, amplitude = 1.0, length = 1.0;

Vector2 womersley(const Point& x, double t) {
  using C = std::complex<double>;
  const double alpha = std::sqrt(omega * rho / eta);  // = 2.507: profile clearly non-parabolic
  const C lambda = alpha * std::sqrt(C(0.0, 1.0));
  const C shape = 1.0 - std::cosh(lambda * x.y()) / std::cosh(lambda);
  const C u = amplitude / (C(0.0, 1.0) * rho * omega) * shape * std::exp(C(0.0, omega * t));
  return {u.real(), 0.0};
}

// Relative L2 velocity error after one period T = 1 with n_steps steps on mesh size h, and the
// largest relative error seen at the quarter periods.
double relative_error(double h, int n_steps) {
  ChannelMeshParams mp;
  mp.length = length;
  mp.h = h;
  const Mesh mesh = make_half_channel(mp);
  FluidParams fluid;
  fluid.rho = rho;
  fluid.eta = eta;
  fluid.viscous_form = ViscousForm::gradient;
  TractionBoundary inlet, outlet;
  inlet.pressure = [](double t) { return length * amplitude * std::cos(omega * t); };
  FluidSolver solver(mesh, fluid,
                     {{"inlet", inlet}, {"outlet", outlet}, {"wall", NoSlipBoundary{}}, {"axis", SymmetryBoundary{}}});
  solver.set_velocity([](const Point& x) { return womersley(x, 0.0); }, 0.0);
  const double dt = 1.0 / n_steps;
  double worst = 0.0;
  for (int n = 1; n <= n_steps; ++n) {
    const double t = n * dt;
    solver.step(t, dt);
    if (n % (n_steps / 4) == 0) {
      const auto exact = [t](const Point& x) { return womersley(x, t); };
      // Normalise by the period's peak profile norm (the profile passes through small values).
      const auto peak = [](const Point& x) { return womersley(x, 0.25); };
      const double norm = std::max(test_support::velocity_l2_norm(mesh, exact), test_support::velocity_l2_norm(mesh, peak));
      worst = std::max(worst, test_support::velocity_l2_error(mesh, solver.state(), exact) / norm);
    }
  }
  return worst;
}

}  // namespace

TEST(Womersley, ErrorFallsWithMeshSizeAndTimeStep) {
  // h and dt halved together: the error is dominated by backward Euler, O(dt), so each halving
  // should cut it by about 2; asserting a factor of at least 1.6 rejects a stagnating scheme.
  std::vector<double> errors;
  for (int level = 0; level < 3; ++level) {
    const double h = 1.0 / (8 << level);
    const int steps = 40 << level;
    errors.push_back(relative_error(h, steps));
    std::printf("h = 1/%d, dt = 1/%d: max relative L2 error over the period %.4e\n", 8 << level, steps, errors.back());
  }
  for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1] / 1.6);
  // The finest level matches the analytic profile within 3 % (measured 2.1 %, almost all of it
  // the O(dt) error of backward Euler at dt = T/160).
  EXPECT_LT(errors.back(), 0.03);
}

TEST(Womersley, ErrorFallsWithTimeStepOnAFineMesh) {
  // Fixed mesh: the time error alone, first order (factor ~2 per halving of dt); the spatial
  // error at h = 1/16 is far below the O(dt) error at these steps. Margin 0.8 against order 1.
  const double coarse = relative_error(1.0 / 16, 40), fine = relative_error(1.0 / 16, 80);
  std::printf("h = 1/16: dt = 1/40 -> %.4e, dt = 1/80 -> %.4e (order %.2f)\n", coarse, fine,
              test_support::observed_order(coarse, fine));
  EXPECT_GT(test_support::observed_order(coarse, fine), 0.8);
}
