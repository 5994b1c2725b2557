// Long: Poiseuille at Re = 50 (eta = 0.03, u_max = 1.5 cm/s) down to h = 1/128. Here the SUPG
// parameter is in its advective regime on the coarse meshes, where the P1 SUPG residual lacks
// -eta Lap(u) and costs O(h): the table shows the pre-asymptotic first order turning into second
// order once tau ~ h^2/(4 nu) (cell Peclet number u h / (2 nu) < 1 for h < 1/25).
#include <gtest/gtest.h>

#include <cstdio>

#include "support/poiseuille.hpp"

TEST(PoiseuilleLong, Reynolds50TableReachesSecondOrderOnFineMeshes) {
  test_support::PoiseuilleCase c;
  c.fluid.eta = 0.03;
  c.gradient = 0.09;
  c.exact_traction = true;
  std::vector<double> errors;
  for (int n : {8, 16, 32, 64, 128}) {
    errors.push_back(test_support::solve(c, 1.0 / n).l2_error);
    std::printf("Re 50, symmetric, exact traction: h = 1/%d: L2 error %.4e%s\n", n, errors.back(),
                errors.size() > 1
                    ? (" order " + std::to_string(test_support::observed_order(errors[errors.size() - 2], errors.back()))).c_str()
                    : "");
  }
  // Asymptotic once tau is viscous-dominated: the last refinement must be close to second order.
  EXPECT_GT(test_support::observed_order(errors[3], errors[4]), 1.7);
}
