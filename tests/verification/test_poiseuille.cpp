// Steady plane Poiseuille flow in the half channel [0, L] x [0, 1] (axis y = 0, wall y = 1),
// driven by a pressure drop G L: u = G/(2 eta) (1 - y^2), p = G (L - x). Verifies the P1/P1
// stabilised solver (SPEC §2) for Stokes and Navier–Stokes, gradient form under pure pressure
// tractions and symmetric form under the exact traction vector.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/poiseuille.hpp"

using namespace engine;

using test_support::PoiseuilleCase;
using test_support::Solution;

namespace {

// Errors on h = 1/4 .. 1/32; asserts the observed L2 order of the last two refinements.
void expect_second_order(const PoiseuilleCase& c, const char* label) {
  std::vector<double> errors;
  for (double h : {1.0 / 4, 1.0 / 8, 1.0 / 16, 1.0 / 32}) {
    const Solution s = test_support::solve(c, h);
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
