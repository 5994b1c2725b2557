// The paper's straight tube without a valve (SPEC §1), pulse p_in(t), one cycle at the default
// dt = 1e-3 on the default mesh (h = 1/32): the run must stay stable through the flow reversal
// of the negative-pressure phase (SPEC §2 (1)-(3): Temam form, outlet backflow term, u_y = 0 inlet).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/run/run.hpp"

using namespace engine;

namespace {

class Watch : public Observer {
 public:
  void on_step(const StepView& step) override {
    const StepRecord& r = step.record;
    max_energy = std::max(max_energy, r.E_k);
    min_q = std::min(min_q, r.Q_in);
    max_q = std::max(max_q, r.Q_in);
    worst_residual = std::max(worst_residual, std::abs(r.P_num) / r.P_visc);
    ++steps;
  }
  double max_energy = 0, min_q = 1e300, max_q = -1e300, worst_residual = 0;
  long steps = 0;
};

}  // namespace

TEST(PaperTube, OneCycleRunsStablyAtDefaultStepOnDefaultMesh) {
  CaseInput input;  // defaults: [0, 6] x [0, 1], h = 1/32; no structure: the tube without valve
  input.boundaries.inlet_pressure = PaperPulse{};
  input.time.grid.steps = 800;
  Watch watch;
  ASSERT_NO_THROW(run(input, {&watch}));  // no NaN, no blow-up (Divergence)
  EXPECT_EQ(watch.steps, 800);
  std::printf("max E_k = %.4e erg/cm, Q in [%.3f, %.3f] cm^2/s, worst |P_num|/P_visc = %.2e\n", watch.max_energy,
              watch.min_q, watch.max_q, watch.worst_residual);
  // The flow reverses during the -p0 plateau (backflow through the outlet is what SPEC §2 (2)
  // stabilises) and stays bounded: an inertia-dominated bound is Q ~ p0/L * t1 * 1 = 25 cm^2/s,
  // two orders below a blow-up; the factor 4 allows for the profile shape.
  EXPECT_LT(watch.min_q, 0.0);
  EXPECT_GT(watch.max_q, 0.0);
  EXPECT_LT(std::max(watch.max_q, -watch.min_q), 4 * 500.0 / 6.0 * 0.3);
  EXPECT_LT(watch.worst_residual, 1e-8);
}
