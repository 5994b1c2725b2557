// The flow-driven inlet (engine/run/channel_flow.hpp, inlet_flow_rate): a parabolic velocity
// profile carrying Q(t) = half the EjectionPulse, through the entry point engine::run on the
// channel without valve. The flux through the inlet follows Q(t) to the interpolation error of
// the parabola (O(h^2): the P1 interpolant of 1 - eta^2 on n uniform intervals integrates to
// 2/3 - 1/(6 n^2), so the relative flux error is 1/(4 n^2) = 1/4096 at h = 1/32), and the energy
// identity closes with the inlet's reaction work to solver precision.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/fluid/ejection_pulse.hpp"
#include "engine/run/run.hpp"

using namespace engine;

namespace {

class Check : public Observer {
 public:
  explicit Check(TimeFunction q) : q_(std::move(q)) {}
  void on_step(const StepView& step) override {
    const StepRecord& r = step.record;
    const double expected = q_(r.t);
    if (std::abs(expected) > 1.0) worst_flux = std::max(worst_flux, std::abs(r.Q_in - expected) / std::abs(expected));
    worst_residual = std::max(worst_residual, std::abs(r.P_num) / std::max(r.P_visc, 1e-30));
    max_inlet_power = std::max(max_inlet_power, std::abs(r.P_in));
    ++steps;
  }
  TimeFunction q_;
  double worst_flux = 0, worst_residual = 0, max_inlet_power = 0;
  long steps = 0;
};

}  // namespace

TEST(FlowInlet, TheInletCarriesThePrescribedFlowAndTheBudgetCloses) {
  const EjectionPulse pulse{10.0, 0.2, 0.5, 0.05, 0.3};
  pulse.validate();
  CaseInput input;
  input.mesh.h = 1.0 / 32;
  input.boundaries.inlet_flow_rate = [pulse](double t) { return 0.5 * pulse(t); };
  input.time.grid.dt = 1e-3;
  input.time.grid.steps = 300;  // one period: the ejection, the backflow, rest
  Check check(input.boundaries.inlet_flow_rate);
  run(input, {&check});
  EXPECT_EQ(check.steps, 300);
  std::printf("worst |Q_in - Q|/Q = %.3e (1/(4 n^2) = %.3e), worst |P_num|/P_visc = %.2e\n", check.worst_flux,
              1.0 / (4.0 * 32 * 32), check.worst_residual);
  EXPECT_LT(check.worst_flux, 1.5 / (4.0 * 32 * 32));  // the interpolation error, with margin
  EXPECT_LT(check.worst_residual, 1e-8);
  EXPECT_GT(check.max_inlet_power, 0.0);
}

TEST(FlowInlet, TheEjectionPulseHoldsItsVolumes) {
  const EjectionPulse pulse{10.0, 0.2, 0.5, 0.05, 0.3};
  // Forward volume = V_ej, backward = V_c (midpoint rule, 1e5 intervals: error ~1e-9).
  double forward = 0, backward = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const double q = pulse((k + 0.5) * 0.3 / n) * 0.3 / n;
    (q > 0 ? forward : backward) += q;
  }
  EXPECT_NEAR(forward, 10.0, 1e-6);
  EXPECT_NEAR(backward, -0.5, 1e-6);
  EXPECT_EQ(pulse(0.27), 0.0);
  EXPECT_THROW((EjectionPulse{10.0, 0.2, 0.5, 0.2, 0.3}.validate()), InvalidInput);
}
