// DFG 2D-1 (Schäfer & Turek 1996): drag of the embedded cylinder from the multipliers against
// the reference c_D = 5.57954 (INDICES-REFERENCE B1).
#include <gtest/gtest.h>

#include <cstdio>

#include "support/dfg_cylinder.hpp"

TEST(DfgCylinder, DragFromMultipliersOnAModerateMesh) {
  // Base h = 0.0205 (20 cells across the channel), 4x finer around the cylinder (D/h = 20),
  // 41 multiplier points. Measured c_D = 5.841 (+4.7 %); the table in docs/validation.md
  // converges at first order to 5.58. 6 % holds this mesh and rejects a wrong force scale.
  const auto r = test_support::dfg_2d1(0.0205, 4);
  std::printf("c_D = %.5f, c_L = %.5f, dp = %.5f, %d vertices, %d points, %d Picard iterations, |P_num|/P_visc = %.2e\n",
              r.drag_coefficient, r.lift_coefficient, r.pressure_difference, r.vertices, r.points,
              r.picard_iterations, r.residual_ratio);
  EXPECT_NEAR(r.drag_coefficient, 5.57954, 0.06 * 5.57954);
  // Lift converges last (SPEC, INDICES-REFERENCE B1): only its order of magnitude is checked.
  EXPECT_LT(std::abs(r.lift_coefficient), 0.2);
  // The energy budget includes the constraint power and closes.
  EXPECT_LT(r.residual_ratio, 1e-8);
}
