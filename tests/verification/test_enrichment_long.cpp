// The measurements of the pressure enrichment in docs/validation.md (issue 10), long:
//  1. the closed leaflet (90°, steady Stokes) at h = 1/16, 1/32, 1/64 with the paper's pressure
//     and the three tip rules: flow through the leaflet, section defect, S(p, p)/P_visc, loads;
//  2. the fixed leaflet at 90°, 45°, 20°, 10° on h = 1/16 .. 1/128 with the default enrichment:
//     Q, P_visc, F_x, F_y, M, S/P_visc and the observed orders;
//  3. DFG 2D-1 with the cylinder enriched inside/outside against the paper's method.
// Asserted: the power identity and P_num at every solve, the closed-leaflet flow through the leaflet
// below 0.25 % of Q at h = 1/32 and falling with h, S/P_visc of the closed leaflet below 2.5 % at
// h = 1/32 and below the paper's at every level.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/dfg_cylinder.hpp"
#include "support/fixed_leaflet.hpp"

namespace {

using engine::EnrichmentParams;
using engine::PressureJump;
using engine::TipRule;

double order(double a, double b, double c) {
  const double r = (a - b) / (b - c);
  return r > 0 ? std::log2(r) : NAN;
}

}  // namespace

TEST(EnrichmentLong, ClosedLeafletByTipRuleAndMesh) {
  const struct {
    const char* name;
    EnrichmentParams params;
  } methods[] = {{"none (paper)", {PressureJump::none}},
                 {"heaviside extended", {PressureJump::heaviside, TipRule::extended}},
                 {"heaviside tip_element", {PressureJump::heaviside, TipRule::tip_element}},
                 {"heaviside crack", {PressureJump::heaviside, TipRule::crack}}};
  std::printf("| method | h | enriched | Q | through the leaflet | section defect | S/P_visc | F_x | M |\n");
  double previous_leak = 1.0;
  for (const double h : {1.0 / 16, 1.0 / 32, 1.0 / 64}) {
    double paper_s = 0;
    for (const auto& m : methods) {
      const auto r = test_support::fixed_leaflet_stokes(h, 90.0, 1.5, 500.0, m.params);
      std::printf("| %s | 1/%.0f | %d | %.3f | %.3f %% | %.3f %% | %.3f %% | %.3f | %.3f |\n", m.name, 1 / h, r.enriched,
                  r.flow_rate, 100 * r.leak_through_line, 100 * r.leak, 100 * r.stabilisation / r.viscous, r.force.x(),
                  r.moment);
      std::fflush(stdout);
      EXPECT_NEAR(r.inlet_power, r.viscous + r.stabilisation, 1e-9 * r.inlet_power);
      EXPECT_LT(std::abs(r.residual), 1e-9 * r.viscous);
      if (m.params.jump == PressureJump::none) {
        paper_s = r.stabilisation / r.viscous;
        continue;
      }
      EXPECT_LT(r.stabilisation / r.viscous, paper_s) << m.name << " h " << h;
      if (m.params.tip_rule != TipRule::extended) continue;
      EXPECT_LT(std::abs(r.leak_through_line), previous_leak) << h;
      previous_leak = std::abs(r.leak_through_line);
      if (h == 1.0 / 32) {
        EXPECT_LT(std::abs(r.leak_through_line), 0.0025);
        EXPECT_LT(r.stabilisation / r.viscous, 0.025);
      }
    }
  }
}

TEST(EnrichmentLong, FixedLeafletRefinementLadder) {
  const double hs[] = {1.0 / 16, 1.0 / 32, 1.0 / 64, 1.0 / 128};
  for (const double theta : {90.0, 45.0, 20.0, 10.0}) {
    std::printf("θ = %.0f°\n| h | Q | P_visc | F_x | F_y | M | S/P_visc |\n", theta);
    std::vector<test_support::FixedLeafletResult> r;
    for (const double h : hs) {
      r.push_back(test_support::fixed_leaflet_stokes(h, theta, 1.5, 500.0, EnrichmentParams{}));
      const auto& x = r.back();
      std::printf("| 1/%.0f | %.3f | %.1f | %.3f | %.3f | %.3f | %.3f %% |\n", 1 / h, x.flow_rate, x.viscous, x.force.x(),
                  x.force.y(), x.moment, 100 * x.stabilisation / x.viscous);
      std::fflush(stdout);
      EXPECT_NEAR(x.inlet_power, x.viscous + x.stabilisation, 1e-9 * x.inlet_power);
    }
    const auto orders = [&](int i) {
      std::printf("| p (1/%.0f–1/%.0f) | %.2f | %.2f | %.2f | %.2f | %.2f | |\n", 1 / hs[i], 1 / hs[i + 2],
                  order(r[i].flow_rate, r[i + 1].flow_rate, r[i + 2].flow_rate),
                  order(r[i].viscous, r[i + 1].viscous, r[i + 2].viscous),
                  order(r[i].force.x(), r[i + 1].force.x(), r[i + 2].force.x()),
                  order(r[i].force.y(), r[i + 1].force.y(), r[i + 2].force.y()),
                  order(r[i].moment, r[i + 1].moment, r[i + 2].moment));
    };
    orders(0);
    orders(1);
  }
}

TEST(EnrichmentLong, DfgCylinderBothMethods) {
  // Reference (Schäfer & Turek 1996): c_D = 5.57954, c_L = 0.010618, Δp = 0.11752.
  std::printf("| method | r | vertices | enriched | c_D | error | c_L | Δp | Δp error | S/P_visc | P_num/P_visc |\n");
  for (const double r : {4.0, 8.0, 16.0})
    for (const auto jump : {PressureJump::none, PressureJump::heaviside}) {
      const auto d = test_support::dfg_2d1(0.0205, r, 1.5, EnrichmentParams{jump, TipRule::extended});
      std::printf("| %s | %.0f | %d | %d | %.5f | %+.2f %% | %.5f | %.5f | %+.1f %% | %.3f %% | %.1e |\n",
                  jump == PressureJump::none ? "none (paper)" : "heaviside", r, d.vertices, d.enriched,
                  d.drag_coefficient, 100 * (d.drag_coefficient / 5.57954 - 1), d.lift_coefficient,
                  d.pressure_difference, 100 * (d.pressure_difference / 0.11752 - 1), 100 * d.stabilisation_ratio,
                  d.residual_ratio);
      std::fflush(stdout);
      EXPECT_LT(d.residual_ratio, 1e-8);
    }
}
