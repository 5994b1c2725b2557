// Steady Stokes past the fixed leaflet with the pressure enrichment (issue 10), against the
// paper's continuous pressure on the same mesh (h = 1/32, the default). The closed leaflet
// (90°): the flow through the leaflet's span of the section x = 2 (the P1 velocity between the
// multiplier points; the stabilisation carries no flux across a cut triangle any more) falls to
// 0.2 % of Q, and the mass defect of that section (Q_in minus the flow through the gap under the
// tip, which adds the stabilisation flux near the tip) from 18 % to 1.6 %; S(p, p) falls from
// 10.5 % to 1.85 % of P_visc. The power identity p_in Q = P_visc + S(p, p), with S split into the
// uncut triangles and both sides of the cut ones, closes to 1e-9 at every angle and tip rule.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/fixed_leaflet.hpp"

namespace {

using engine::EnrichmentParams;
using engine::PressureJump;
using engine::TipRule;

void print(const char* method, double theta, const test_support::FixedLeafletResult& r) {
  std::printf("%-22s theta %4.0f: enriched %3d, Q = %9.4f, leak through the leaflet %8.4f %%, section defect %8.4f %%, "
              "S/P_visc = %7.3f %% (cut -/+ %.3e %.3e), F = (%8.3f, %8.3f), M = %8.4f, P_num/P_visc = %.1e\n",
              method, theta, r.enriched, r.flow_rate, 100 * r.leak_through_line, 100 * r.leak,
              100 * r.stabilisation / r.viscous,
              r.stabilisation_cut_minus, r.stabilisation_cut_plus, r.force.x(), r.force.y(), r.moment,
              std::abs(r.residual) / r.viscous);
}

}  // namespace

TEST(FixedLeafletEnriched, ClosedLeafletDoesNotLeakAndThePowerIdentityCloses) {
  const double h = 1.0 / 32;
  const auto paper = test_support::fixed_leaflet_stokes(h, 90.0, 1.5, 500.0, {PressureJump::none});
  const auto extended = test_support::fixed_leaflet_stokes(h, 90.0, 1.5, 500.0, {PressureJump::heaviside, TipRule::extended});
  const auto tip = test_support::fixed_leaflet_stokes(h, 90.0, 1.5, 500.0, {PressureJump::heaviside, TipRule::tip_element});
  const auto crack = test_support::fixed_leaflet_stokes(h, 90.0, 1.5, 500.0, {PressureJump::heaviside, TipRule::crack});
  print("none (paper)", 90, paper);
  print("heaviside extended", 90, extended);
  print("heaviside tip_element", 90, tip);
  print("heaviside crack", 90, crack);
  // The paper's method loses 18 % of Q at the section (SPEC §2's weakness), so the test can fail.
  EXPECT_GT(paper.leak, 0.10);
  // The enriched pressure (default tip rule): measured 0.196 % through the leaflet (the issue's
  // target is 0.1 %: unmet at this mesh, docs/validation.md), 1.59 % section defect, 1.85 % S/P_visc.
  EXPECT_LT(std::abs(extended.leak_through_line), 0.003);
  EXPECT_LT(extended.leak, 0.025);
  EXPECT_LT(extended.stabilisation, 0.025 * extended.viscous);
  EXPECT_GT(paper.stabilisation, 0.10 * paper.viscous);
  EXPECT_GT(extended.enriched, 0);
  // The tip rules by measurement: extended leaks least (the other two leave the tip triangle's
  // stabilisation acting across the jump).
  EXPECT_LT(extended.leak, tip.leak);
  EXPECT_LT(tip.leak, crack.leak);
  for (const auto* r : {&paper, &extended, &tip, &crack}) {
    EXPECT_NEAR(r->inlet_power, r->viscous + r->stabilisation, 1e-9 * r->inlet_power);
    EXPECT_LT(r->max_kinematic_error, 1e-10 * r->max_velocity);
  }
}

TEST(FixedLeafletEnriched, PowerIdentityAtFourAngles) {
  for (double theta : {45.0, 20.0, 10.0}) {
    const auto paper = test_support::fixed_leaflet_stokes(1.0 / 32, theta, 1.5, 500.0, {PressureJump::none});
    const auto r = test_support::fixed_leaflet_stokes(1.0 / 32, theta, 1.5, 500.0, {});
    print("none (paper)", theta, paper);
    print("heaviside extended", theta, r);
    EXPECT_GT(r.enriched, 0) << theta;
    EXPECT_NEAR(r.inlet_power, r.viscous + r.stabilisation, 1e-9 * r.inlet_power) << theta;
    EXPECT_GT(r.stabilisation_cut_minus + r.stabilisation_cut_plus, 0.0) << theta;
    // The stabilisation no longer carries a flux through the leaflet: it falls at every angle.
    EXPECT_LT(r.stabilisation, paper.stabilisation) << theta;
    EXPECT_GT(r.force.x(), 0.0) << theta;
    EXPECT_GT(r.moment, 0.0) << theta;
  }
}
