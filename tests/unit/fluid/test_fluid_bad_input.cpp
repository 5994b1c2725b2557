// Bad input to the fluid solver: typed exceptions whose message names the parameter and value;
// a step that explodes stops with Divergence naming the time, the step and what exploded.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/common/errors.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"

using namespace engine;

namespace {

Mesh small_channel() {
  ChannelMeshParams mp;
  mp.length = 2.0;
  mp.h = 0.25;
  return make_half_channel(mp);
}

std::vector<BoundarySpec> paper_boundaries() {
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = PaperPulse{};
  return channel_boundaries(bc);
}

// Expects `f` to throw E with every fragment in its message.
template <class E, class F>
void expect_error(F f, std::initializer_list<const char*> fragments) {
  try {
    f();
    FAIL() << "no exception";
  } catch (const E& e) {
    const std::string message = e.what();
    for (const char* fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

}  // namespace

TEST(FluidBadInput, NonPositiveDensityOrViscosityIsRejectedByName) {
  const Mesh mesh = small_channel();
  FluidParams fluid;
  fluid.rho = 0.0;
  expect_error<InvalidInput>([&] { FluidSolver(mesh, fluid, paper_boundaries()); }, {"fluid.rho", "= 0"});
  fluid = FluidParams{};
  fluid.eta = -0.03;
  expect_error<InvalidInput>([&] { FluidSolver(mesh, fluid, paper_boundaries()); }, {"fluid.eta", "-0.03"});
  fluid = FluidParams{};
  fluid.pressure_stabilisation = -1;
  expect_error<InvalidInput>([&] { FluidSolver(mesh, fluid, paper_boundaries()); }, {"fluid.pressure_stabilisation"});
  fluid = FluidParams{};
  fluid.linear_solver.refactorisation_interval = 0;
  expect_error<InvalidInput>([&] { FluidSolver(mesh, fluid, paper_boundaries()); },
                             {"linear_solver.refactorisation_interval"});
  fluid = FluidParams{};
  fluid.linear_solver.refactorise_above_iterations = -1;
  expect_error<InvalidInput>([&] { FluidSolver(mesh, fluid, paper_boundaries()); },
                             {"linear_solver.refactorise_above_iterations", "-1"});
  fluid = FluidParams{};
  fluid.linear_solver.refactorisation_cost = -2;
  expect_error<InvalidInput>([&] { FluidSolver(mesh, fluid, paper_boundaries()); },
                             {"linear_solver.refactorisation_cost", "-2"});
}

TEST(FluidBadInput, NonPositiveTimeStepIsRejected) {
  const Mesh mesh = small_channel();
  FluidSolver solver(mesh, FluidParams{}, paper_boundaries());
  expect_error<InvalidInput>([&] { solver.step(0.0, 0.0); }, {"dt", "= 0"});
  expect_error<InvalidInput>([&] { solver.step(-1e-3, -1e-3); }, {"dt", "-0.001"});
}

TEST(FluidBadInput, BoundaryConditionsMustCoverEveryTagExactlyOnce) {
  const Mesh mesh = small_channel();
  auto boundaries = paper_boundaries();
  boundaries.pop_back();  // drop the axis
  expect_error<InvalidInput>([&] { FluidSolver(mesh, FluidParams{}, boundaries); }, {"axis", "no condition"});
  boundaries = paper_boundaries();
  boundaries.push_back({"walls", NoSlipBoundary{}});
  expect_error<InvalidInput>([&] { FluidSolver(mesh, FluidParams{}, boundaries); }, {"walls", "inlet, outlet, wall, axis"});
  boundaries = paper_boundaries();
  boundaries.push_back({"wall", NoSlipBoundary{}});
  expect_error<InvalidInput>([&] { FluidSolver(mesh, FluidParams{}, boundaries); }, {"wall", "given twice"});
}

TEST(FluidBadInput, SymmetryOnACurvedBoundaryIsRejected) {
  ChannelMeshParams mp;
  mp.h = 0.25;
  mp.wall_profile = sinus_wall();
  const Mesh mesh = make_half_channel(mp);
  auto boundaries = paper_boundaries();
  boundaries[2].condition = SymmetryBoundary{};  // the sinus wall is not axis-aligned
  expect_error<InvalidInput>([&] { FluidSolver(mesh, FluidParams{}, boundaries); }, {"wall", "axis-aligned"});
}

TEST(FluidBadInput, BlowUpStopsTheRunWithTimeStepAndCause) {
  const Mesh mesh = small_channel();
  FluidParams fluid;
  fluid.blowup_velocity = 1e-3;  // the first step's velocity (~0.3 cm/s) exceeds it
  FluidSolver solver(mesh, fluid, paper_boundaries());
  expect_error<Divergence>([&] { solver.step(1e-3, 1e-3); },
                           {"t = 0.001", "step 1", "max |u|", "fluid.blowup_velocity"});
}

TEST(FluidBadInput, NonFiniteSolutionStopsTheRun) {
  const Mesh mesh = small_channel();
  ChannelBoundaryOptions bc;
  bc.inlet_pressure = [](double t) { return t > 1.5e-3 ? std::numeric_limits<double>::quiet_NaN() : 500.0; };
  FluidSolver solver(mesh, FluidParams{}, channel_boundaries(bc));
  solver.step(1e-3, 1e-3);
  try {
    solver.step(2e-3, 1e-3);
    FAIL() << "no exception";
  } catch (const Divergence& e) {
    EXPECT_EQ(e.step(), 2);
    EXPECT_DOUBLE_EQ(e.time(), 2e-3);
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
}
