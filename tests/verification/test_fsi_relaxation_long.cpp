// Long: the paper's Test 1 opening phase (h = 1/16, θ_block = 45°, t in [0, 0.2]) coupled with
// Aitken against constant relaxation μ = 0.3 .. 1.0: mean coupling iterations per step.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/paper_fsi.hpp"

TEST(FsiRelaxationLong, AitkenNeedsFewerIterationsThanTheBestConstantRelaxation) {
  // Opening phase only (t in [0, 0.2]: the leaflet moves at every step, so every step couples).
  // Constant relaxation converges only geometrically (the clamp at the stop, t ~ 0.2, needs
  // many iterations to bring ω to 0): allow it 200.
  test_support::PaperFsiOptions o;
  o.t_end = 0.2;
  o.max_coupling_iterations = 200;
  const auto mean_iterations = [&](const test_support::PaperFsiOptions& options) {
    double sum = 0;
    for (const auto& x : test_support::run_paper_fsi(options)) sum += x.iterations;
    return sum / (options.t_end / options.dt);
  };
  const double aitken = mean_iterations(o);
  double best_constant = 1e300;
  o.acceleration = engine::CouplingParams::Acceleration::constant;
  for (double mu : {0.3, 0.5, 0.7, 0.9, 1.0}) {
    o.constant_relaxation = mu;
    const double m = mean_iterations(o);
    std::printf("constant relaxation %.1f: mean %.2f iterations per step\n", mu, m);
    best_constant = std::min(best_constant, m);
  }
  std::printf("Aitken: mean %.2f iterations per step\n", aitken);
  EXPECT_LT(aitken, best_constant);
}
