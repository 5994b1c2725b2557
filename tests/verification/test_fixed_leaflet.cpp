// Steady Stokes with the leaflet fixed at 90, 45, 20, 10 degrees under p_in = 500 (issue "The
// embedded valve"): the kinematic constraint holds at solver precision at every point, and the
// discrete power identity p_in Q = P_visc + S(p, p) closes (SPEC §2: only the sign of S used
// here gives it).
#include <gtest/gtest.h>

#include <cstdio>

#include "support/fixed_leaflet.hpp"

TEST(FixedLeaflet, KinematicsAndPowerIdentityAtFourAngles) {
  for (double theta : {90.0, 45.0, 20.0, 10.0}) {
    const auto r = test_support::fixed_leaflet_stokes(1.0 / 16, theta);
    std::printf("theta %4.0f: N = %d, cond %.2e, Q = %.4f, P_visc = %.4f, S = %.4f (leakage S/(p Q) = %.3e), "
                "F = (%.3f, %.3f), M = %.4f, max |u(x_i)| = %.2e\n",
                theta, r.points, r.conditioning, r.flow_rate, r.viscous, r.stabilisation,
                r.stabilisation / r.inlet_power, r.force.x(), r.force.y(), r.moment, r.max_kinematic_error);
    // Kinematics: the constraint rows are solved by a direct LU; 1e-10 of the largest velocity
    // is far above round-off (1e-13) and far below any discretisation effect.
    EXPECT_LT(r.max_kinematic_error, 1e-10 * r.max_velocity) << theta;
    // Power identity p_in Q = P_visc + S(p, p) (steady Stokes, u_Σ = 0): to 1e-9 relative.
    EXPECT_NEAR(r.inlet_power, r.viscous + r.stabilisation, 1e-9 * r.inlet_power) << theta;
    EXPECT_NEAR(r.constraint_power, 0.0, 1e-9 * r.inlet_power) << theta;
    // Positive inlet pressure pushes the leaflet downstream: F_x > 0 and an opening (ccw) moment.
    EXPECT_GT(r.force.x(), 0.0) << theta;
    EXPECT_GT(r.moment, 0.0) << theta;
  }
}
