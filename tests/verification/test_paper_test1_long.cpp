// Long: the paper's Test 1, cases 1-3 (θ_block = 10°, 20°, 45°), t in [0, 4] (five periods),
// h = 1/16, dt = 1e-3, implicit coupling with Aitken (SPEC §5, Fig. 5). h = 1/16 keeps the three
// cases near 10 minutes on 2 cores; the default mesh h = 1/32 takes about 4x longer per case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/paper_fsi.hpp"

// Parameter: the paper's time scheme (false: Euler, the transient SUPG τ) or a protocol's
// default (true: BDF2 for fluid and leaflet, the steady τ).
class PaperTest1Long : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(TimeScheme, PaperTest1Long, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Bdf2SteadyTau" : "EulerTransientTau"; });

TEST_P(PaperTest1Long, PlateausDissipationOrderingAndEnergyIdentity) {
  std::vector<double> last_cycle_dissipation;
  for (double block : {10.0, 20.0, 45.0}) {
    test_support::PaperFsiOptions o;
    if (GetParam()) o = test_support::with_protocol_time_defaults(o);
    o.h = 1.0 / 16;
    o.block_deg = block;
    o.t_end = 4.0;
    const auto s = test_support::run_paper_fsi(o);
    double viscous = 0, numerical = 0, worst = 0, iterations = 0, min_tip = 1, max_tip = 0;
    for (const auto& x : s) {
      worst = std::max(worst, x.residual_ratio);
      iterations += x.iterations;
      if (x.t > 3.2 + 1e-9) {  // the last period [3.2, 4.0]
        viscous += o.dt * x.viscous;
        numerical += o.dt * x.numerical;
        min_tip = std::min(min_tip, x.tip_y);
        max_tip = std::max(max_tip, x.tip_y);
      }
    }
    const double open_tip = 1 - 0.8 * std::sin(block * std::numbers::pi / 180);
    std::printf("block %2.0f: last period int P_visc = %.4e, numerical %.4e (%.1f %%), tip in [%.4f, %.4f] "
                "(open plateau %.4f), mean iterations %.2f, worst |P_num|/P_visc %.2e\n",
                block, viscous, numerical, 100 * numerical / viscous, min_tip, max_tip, open_tip, iterations / s.size(),
                worst);
    // Plateaus: the tip ordinate reaches the open stop and the closed value 0.2 in the last
    // period (exactly: the stops clamp θ).
    EXPECT_NEAR(max_tip, open_tip, 1e-9) << block;
    EXPECT_NEAR(min_tip, 0.2, 1e-9) << block;
    EXPECT_LT(worst, 1e-8) << block;
    last_cycle_dissipation.push_back(viscous);
  }
  // SPEC §5: the strongest stenosis dissipates most: case 3 > case 2 > case 1.
  EXPECT_GT(last_cycle_dissipation[2], last_cycle_dissipation[1]);
  EXPECT_GT(last_cycle_dissipation[1], last_cycle_dissipation[0]);
}
