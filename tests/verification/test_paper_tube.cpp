// The paper's straight tube without a valve (SPEC §1), pulse p_in(t), one cycle at the default
// dt = 1e-3 on the default mesh (h = 1/32): the run must stay stable through the flow reversal
// of the negative-pressure phase (SPEC §2 (1)-(3): Temam form, outlet backflow term, u_y = 0 inlet).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/time_loop.hpp"

using namespace engine;

namespace {

class Watch : public StepObserver {
 public:
  void on_step(const FluidSolver& solver, long) override {
    const auto& e = solver.energy();
    max_energy = std::max(max_energy, e.kinetic_energy);
    min_q = std::min(min_q, -e.boundary("inlet")->flow_rate);
    max_q = std::max(max_q, -e.boundary("inlet")->flow_rate);
    worst_residual = std::max(worst_residual, std::abs(e.residual()) / e.viscous_dissipation);
    ++steps;
  }
  double max_energy = 0, min_q = 1e300, max_q = -1e300, worst_residual = 0;
  long steps = 0;
};

}  // namespace

TEST(PaperTube, OneCycleRunsStablyAtDefaultStepOnDefaultMesh) {
  ChannelMeshParams mp;  // defaults: [0, 6] x [0, 1], h = 1/32
  const Mesh mesh = make_half_channel(mp);
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  FluidSolver solver(mesh, FluidParams{}, channel_boundaries(bc));
  TimeGrid grid;
  grid.steps = 800;
  Watch watch;
  ASSERT_NO_THROW(run_time_loop(solver, grid, {&watch}));  // no NaN, no blow-up (Divergence)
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
