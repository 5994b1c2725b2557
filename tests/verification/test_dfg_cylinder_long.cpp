// Long: DFG 2D-1 drag convergence table (refinement 4, 8, 16 around the cylinder) with
// Richardson extrapolation at the observed order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/dfg_cylinder.hpp"

TEST(DfgCylinderLong, DragConvergesToTheReference) {
  std::vector<double> drag;
  for (double refinement : {4.0, 8.0, 16.0}) {
    const auto r = test_support::dfg_2d1(0.0205, refinement);
    drag.push_back(r.drag_coefficient);
    std::printf("refinement %g (D/h = %.0f): %d vertices, %d points: c_D = %.5f (%+.2f %%), c_L = %.5f, dp = %.5f\n",
                refinement, 0.1 * refinement / 0.0205, r.vertices, r.points, r.drag_coefficient,
                100 * (r.drag_coefficient / 5.57954 - 1), r.lift_coefficient, r.pressure_difference);
  }
  const double ratio = (drag[0] - drag[1]) / (drag[1] - drag[2]);
  const double order = std::log2(ratio);
  const double extrapolated = drag[2] + (drag[2] - drag[1]) / (ratio - 1);
  std::printf("observed order %.2f, extrapolated c_D = %.5f (%+.2f %%)\n", order, extrapolated,
              100 * (extrapolated / 5.57954 - 1));
  ASSERT_GT(ratio, 1.2) << "not asymptotic";
  EXPECT_NEAR(extrapolated, 5.57954, 0.01 * 5.57954);
}
