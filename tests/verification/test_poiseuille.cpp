// Steady plane Poiseuille flow in the half channel [0, L] x [0, 1] (axis y = 0, wall y = 1),
// driven by a pressure drop G L: u = G/(2 eta) (1 - y^2), p = G (L - x). Verifies the P1/P1
// stabilised solver (SPEC §2) for Stokes and Navier–Stokes, gradient form under pure pressure
// tractions and symmetric form under the exact traction vector.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "support/fem_norms.hpp"

using namespace engine;

namespace {

struct PoiseuilleCase {
  double length = 2.0;
  // G [dyn/cm^3] and eta = 0.3: u_max = G/(2 eta) = 1.5 cm/s, Re = u_max/nu = 5. At this Re the
  // SUPG parameter is in its viscous regime (tau ~ h^2/(4 nu)) on h <= 1/8, where the P1 SUPG
  // residual's missing -eta Lap(u) costs O(h^2) only; the Re = 50 table (first order before
  // h = 1/64) is in test_poiseuille_long.cpp and docs/validation.md.
  double gradient = 0.9;
  FluidParams fluid = [] {
    FluidParams f;
    f.eta = 0.3;
    return f;
  }();
  bool exact_traction = false;  // symmetric form: impose sigma n of the exact solution
  bool zero_tangential = false;  // u_y = 0 on inlet and outlet (exact for this flow)

  Vector2 exact(const Point& x) const { return {gradient / (2 * fluid.eta) * (1 - x.y() * x.y()), 0.0}; }

  std::vector<BoundarySpec> boundaries() const {
    TractionBoundary inlet, outlet;
    inlet.zero_tangential_velocity = outlet.zero_tangential_velocity = zero_tangential;
    inlet.pressure = [p = gradient * length](double) { return p; };
    if (exact_traction) {
      // sigma n with sigma = -p I + eta (grad u + grad u^T): tangential part -+ eta du_x/dy = +- G y.
      inlet.traction = [G = gradient](const Point& x, double) { return Vector2(0.0, G * x.y()); };
      outlet.traction = [G = gradient](const Point& x, double) { return Vector2(0.0, -G * x.y()); };
    }
    return {{"inlet", inlet}, {"outlet", outlet}, {"wall", NoSlipBoundary{}}, {"axis", SymmetryBoundary{}}};
  }
};

struct Solution {
  double l2_error;
  double relative_l2_error;
  double flow_rate;
  double max_pressure_error;
};

Solution solve(const PoiseuilleCase& c, double h) {
  ChannelMeshParams mp;
  mp.length = c.length;
  mp.h = h;
  const Mesh mesh = make_half_channel(mp);
  FluidSolver solver(mesh, c.fluid, c.boundaries());
  SteadyParams steady;
  steady.tolerance = 1e-12;
  solver.solve_steady(steady);
  const auto exact = [&](const Point& x) { return c.exact(x); };
  Solution s;
  s.l2_error = test_support::velocity_l2_error(mesh, solver.state(), exact);
  s.relative_l2_error = s.l2_error / test_support::velocity_l2_norm(mesh, exact);
  s.flow_rate = -solver.flow_rate("inlet");
  const auto p = solver.pressure();
  s.max_pressure_error = 0.0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    s.max_pressure_error =
        std::max(s.max_pressure_error, std::abs(p[v] - c.gradient * (c.length - mesh.vertices[v].x())));
  return s;
}

// Errors on h = 1/4 .. 1/32; asserts the observed L2 order of the last two refinements.
void expect_second_order(const PoiseuilleCase& c, const char* label) {
  std::vector<double> errors;
  for (double h : {1.0 / 4, 1.0 / 8, 1.0 / 16, 1.0 / 32}) {
    const Solution s = solve(c, h);
    errors.push_back(s.l2_error);
    std::printf("%s h = 1/%g: L2 error %.4e (relative %.3e), Q = %.6f (exact %.6f), max |p - p_exact| / (G L) = %.2e\n",
                label, 1 / h, s.l2_error, s.relative_l2_error, s.flow_rate, c.gradient / (3 * c.fluid.eta),
                s.max_pressure_error / (c.gradient * c.length));
    // No checkerboard: the nodal pressure follows the imposed linear drop everywhere. 2 % of the
    // drop is far below the O(1) node-to-node swings of an unstable P1/P1 pressure.
    if (h <= 1.0 / 16) {
      EXPECT_LT(s.max_pressure_error, 0.02 * c.gradient * c.length) << label << " h = " << h;
    }
  }
  for (std::size_t i = 1; i < errors.size(); ++i)
    std::printf("%s order %zu: %.3f\n", label, i, test_support::observed_order(errors[i - 1], errors[i]));
  // P1 velocity: L2 error O(h^2). The margin [1.8, 2.3] allows the pre-asymptotic drift seen
  // in the table printed above while rejecting a first-order (or inconsistent) scheme.
  const double order = test_support::observed_order(errors[errors.size() - 2], errors.back());
  EXPECT_GT(order, 1.8) << label;
  EXPECT_LT(order, 2.3) << label;
}

}  // namespace

TEST(Poiseuille, StokesGradientFormUnderPressureTractionsConvergesAtSecondOrder) {
  PoiseuilleCase c;
  c.fluid.convection = false;
  c.fluid.viscous_form = ViscousForm::gradient;
  expect_second_order(c, "stokes/gradient");
}

TEST(Poiseuille, NavierStokesGradientFormUnderPressureTractionsConvergesAtSecondOrder) {
  PoiseuilleCase c;
  c.fluid.viscous_form = ViscousForm::gradient;
  expect_second_order(c, "ns/gradient");
}

TEST(Poiseuille, StokesSymmetricFormUnderExactTractionConvergesAtSecondOrder) {
  PoiseuilleCase c;
  c.fluid.convection = false;
  c.exact_traction = true;
  expect_second_order(c, "stokes/symmetric");
}

TEST(Poiseuille, NavierStokesSymmetricFormUnderExactTractionConvergesAtSecondOrder) {
  PoiseuilleCase c;
  c.exact_traction = true;
  expect_second_order(c, "ns/symmetric");
}
