// Dynamics of the paper's Test 1 (SPEC §1, §5) on a coarse mesh (h = 1/16), θ_block = 45°:
// positive inlet pressure opens the valve (θ decreases) up to its stop, where it stays while the
// moment pushes into it; negative pressure closes it back to 90°, where it stays while the moment
// pushes into that stop. The coupled energy budget (with P_valve and the enriched pressure's
// terms) closes every step. With the pressure enrichment (the default) the closed leaflet feels
// the inlet pressure turning positive (p_in > 0 from t = 0.75) and is released at t = 0.786; the
// paper's continuous pressure kept it closed past t = 0.8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "support/paper_fsi.hpp"

using test_support::FsiSample;

namespace {

// closes_within_the_cycle: the leaflet is back at 90° before t = 0.8 (the structured h = 1/16
// mesh); otherwise it must at least have turned 10° back towards closing by t = 0.75.
// rebound_deg: how far the leaflet may leave its 45° stop again during the opening plateau (a moment
// reversal just after the impact; 0: never).
void expect_opens_to_its_stop_and_closes(const std::vector<FsiSample>& s, bool closes_within_the_cycle,
                                         double rebound_deg = 0.0) {
  double sum = 0, worst = 0, rebound = 0;
  int max_iterations = 0;
  bool reached_stop = false, stayed = true, stayed_closed = true;
  double closed_at = -1, released_at = -1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    sum += s[i].iterations;
    max_iterations = std::max(max_iterations, s[i].iterations);
    worst = std::max(worst, s[i].residual_ratio);
    // Opening phase (p_in = +p0 on [0, 0.3)): θ never increases before the stop, and stays within
    // rebound_deg of it after.
    if (s[i].t < 0.3 && i > 0 && !reached_stop) {
      EXPECT_LE(s[i].theta_deg, s[i - 1].theta_deg + 1e-12) << "t = " << s[i].t;
    }
    if (s[i].t < 0.3 && reached_stop) {
      EXPECT_LE(s[i].theta_deg, 45.0 + rebound_deg + 1e-12) << "t = " << s[i].t;
      rebound = std::max(rebound, s[i].theta_deg - 45.0);
    }
    if (std::abs(s[i].theta_deg - 45.0) < 1e-9) reached_stop = true;
    // At the stop, the leaflet stays while the moment pushes into it (M > 0).
    if (reached_stop && s[i].moment > 0 && i > 0 && std::abs(s[i - 1].theta_deg - 45.0) < 1e-9)
      stayed = stayed && std::abs(s[i].theta_deg - 45.0) < 1e-9;
    if (s[i].t > 0.5 && closed_at < 0 && s[i].theta_deg == 90.0) closed_at = s[i].t;
    // At the closing stop, the leaflet stays while the moment pushes into it (M < 0).
    if (closed_at > 0 && i > 0 && s[i - 1].theta_deg == 90.0) {
      if (s[i].moment < 0) stayed_closed = stayed_closed && s[i].theta_deg == 90.0;
      else if (released_at < 0 && s[i].theta_deg < 90.0) released_at = s[i].t;
    }
  }
  std::printf("mean coupling iterations %.2f, max %d, worst |P_num|/P_visc %.2e, closed at t = %.3f, released at "
              "t = %.3f, final θ %.3f, rebound off the 45° stop %.3f°\n", sum / s.size(), max_iterations, worst, closed_at,
              released_at, s.back().theta_deg, rebound);
  EXPECT_TRUE(reached_stop);
  EXPECT_TRUE(stayed);
  // Tip ordinate at the 45° stop: 1 - 0.8 sin 45° = 0.4343 (the paper's Fig. 5 plateau).
  const auto at_stop = std::find_if(s.begin(), s.end(), [](const FsiSample& x) { return x.t >= 0.3; });
  EXPECT_NEAR(at_stop->tip_y, 1 - 0.8 * std::sin(M_PI / 4), 1e-9);
  EXPECT_LE(sum / s.size(), 4.0);  // issue target: mean <= 4 with Aitken
  EXPECT_LT(worst, 1e-8);          // energy identity including P_valve
  if (!closes_within_the_cycle) {
    const auto at = [&](double t) {
      return std::find_if(s.begin(), s.end(), [&](const FsiSample& x) { return x.t >= t - 1e-12; })->theta_deg;
    };
    EXPECT_GT(at(0.75), at(0.5) + 10.0);
    return;
  }
  // Closing: the -p0 plateau brings it back to the 90° stop (tip 0.2) before the end of the cycle,
  // and it is not released before the inlet pressure turns positive (t = 0.75).
  ASSERT_GT(closed_at, 0.5);
  EXPECT_LT(closed_at, 0.8);
  const auto closed = std::find_if(s.begin(), s.end(), [&](const FsiSample& x) { return x.t >= closed_at; });
  EXPECT_NEAR(closed->tip_y, 0.2, 1e-9);
  EXPECT_TRUE(stayed_closed);
  EXPECT_TRUE(released_at < 0 || released_at > 0.75) << released_at;
  EXPECT_GT(s.back().theta_deg, 89.0);
}

}  // namespace

TEST(FsiDynamics, PulseOpensTheValveToItsStopAndClosesIt) {
  test_support::PaperFsiOptions o;  // h = 1/16, dt = 1e-3, block 45°, t in [0, 0.8]
  expect_opens_to_its_stop_and_closes(test_support::run_paper_fsi(o), true);
}

// The same with a protocol's time defaults (BDF2 for fluid and leaflet, the steady SUPG τ): the
// scheme the study runs keeps the paper's opening, stops, closing and energy identity.
TEST(FsiDynamics, TheSameWithBdf2AndTheSteadySupgTau) {
  const test_support::PaperFsiOptions o = test_support::with_protocol_time_defaults({});
  expect_opens_to_its_stop_and_closes(test_support::run_paper_fsi(o), true);
}

// The same with the projected pressure stabilisation (fluid.pressure_stabilisation_form): its lagged
// projection keeps the opening, the stops, the closing and the energy identity (now with
// S = c (grad p - xi, grad p)). Just after reaching the 45° stop the moment reverses for a few
// milliseconds and the leaflet leaves the stop by 0.275° here (h = 1/16, dt = 1e-3; 0.103° before
// the cut triangles were projected per side, which damps less at the leaflet). That is the finer
// solution's behaviour, not an artefact: the full form does the same at h = 1/64 (0.017°, moment
// down to -26 dyn) and the projected one at 1/32 (0.028°; 0.014° and -34 dyn before the per-side
// projection), while the full form at 1/32 keeps the moment positive (+6.6 dyn; the study's first
// cycle at dt = 2e-3, docs/validation.md). Bound: 0.5°; at dt = 2e-3 the rebound falls from 0.068° at
// 1/16 to 0.028° at 1/32.
TEST(FsiDynamics, TheSameWithTheProjectedPressureStabilisation) {
  test_support::PaperFsiOptions o = test_support::with_protocol_time_defaults({});
  o.pressure_stabilisation_form = engine::PressureStabilisationForm::projected;
  expect_opens_to_its_stop_and_closes(test_support::run_paper_fsi(o), true, 0.5);
}

// The same in the protocols' scheme (geometry-explicit, bordered, the joint solve for ω): its step
// builds its right-hand side itself (ConstrainedSolver::rhs_of with the enrichment's per-side
// projection), which the implicit scheme's solve does not share; the energy identity checks that
// the equations solved are the ones the budget counts. Measured: worst |P_num|/P_visc 3.1e-10,
// rebound 0.223°; with the step's right-hand side built without the enrichment, 2.74 (tried).
TEST(FsiDynamics, TheProjectedFormInTheProtocolsScheme) {
  test_support::PaperFsiOptions o = test_support::with_protocol_time_defaults({});
  o.pressure_stabilisation_form = engine::PressureStabilisationForm::projected;
  o.scheme = engine::CouplingScheme::geometry_explicit;
  o.augmented_solve = engine::AugmentedSolve::bordered;
  expect_opens_to_its_stop_and_closes(test_support::run_paper_fsi(o), true, 0.5);
}

// The same on the unstructured Gmsh channel refined in the leaflet's sweep (cells h/2 there): the
// moving leaflet, its enrichment, its stops and the energy identity do not depend on a structured
// mesh. On this coarse mesh (h = 1/16 away from the leaflet) the forward flow decelerates less
// under the negative pressure than on the structured one (Q at t = 0.4: 11.6 against 7.7 cm²/s;
// at h = 1/32 the two meshes give 9.5 and 8.8: they bracket it), so the leaflet, at 67° by
// t = 0.75, is not closed before the pulse reopens it (measured, docs/validation.md).
TEST(FsiDynamics, SameOnTheGmshMeshRefinedAboutTheLeaflet) {
  test_support::PaperFsiOptions o;
  o.leaflet_refinement = 2.0;
  expect_opens_to_its_stop_and_closes(test_support::run_paper_fsi(o), false);
}

// A prescribed motion (valve.mode prescribed; scripts/prescribe_motion.py freezes a free run's):
// the free run's θ at every step, replayed as a piecewise-linear θ(t) in the protocols' scheme
// (geometry-explicit, adaptive). The leaflet follows the table to rounding, and each step takes one
// augmented solve (a GMRES fallback's second solve aside): the motion does not depend on the
// load, so the split x0 + ω x1 of a free geometry-explicit step (two solves while it moves) is one
// right-hand side. The energy identity closing every step checks that right-hand side: built
// without the enrichment's terms it fails by orders of magnitude (TheProjectedFormInTheProtocolsScheme).
TEST(FsiDynamics, APrescribedMotionIsFollowedWithOneSolvePerStep) {
  test_support::PaperFsiOptions o = test_support::with_protocol_time_defaults({});
  o.scheme = engine::CouplingScheme::geometry_explicit;
  o.augmented_solve = engine::AugmentedSolve::adaptive;
  o.t_end = 0.4;  // the opening, the rest on the stop, the start of the closing
  const std::vector<FsiSample> free_run = test_support::run_paper_fsi(o);
  std::vector<double> times{0.0}, degrees{90.0};
  for (const FsiSample& s : free_run) {
    times.push_back(s.t);
    degrees.push_back(s.theta_deg);
  }
  o.prescribed_theta_deg = [times, degrees](double t) {
    const auto upper = std::upper_bound(times.begin(), times.end(), t);
    if (upper == times.begin()) return degrees.front();
    if (upper == times.end()) return degrees.back();
    const std::size_t i = static_cast<std::size_t>(upper - times.begin());
    const double w = (t - times[i - 1]) / (times[i] - times[i - 1]);
    return (1 - w) * degrees[i - 1] + w * degrees[i];
  };
  const std::vector<FsiSample> replay = test_support::run_paper_fsi(o);
  ASSERT_EQ(replay.size(), free_run.size());
  double worst = 0, worst_theta = 0;
  int moving = 0;
  for (std::size_t i = 0; i < replay.size(); ++i) {
    worst = std::max(worst, replay[i].residual_ratio);
    worst_theta = std::max(worst_theta, std::abs(replay[i].theta_deg - free_run[i].theta_deg));
    const long before = i > 0 ? replay[i - 1].augmented_solves - replay[i - 1].fallbacks : 0;
    EXPECT_EQ(replay[i].augmented_solves - replay[i].fallbacks - before, 1) << "t = " << replay[i].t;
    moving += i > 0 && replay[i].theta_deg != replay[i - 1].theta_deg;
  }
  std::printf("%d moving steps of %zu; worst |P_num|/P_visc %.2e, θ off the table by %.1e°\n", moving, replay.size(),
              worst, worst_theta);
  EXPECT_GT(moving, 100);
  EXPECT_LT(worst_theta, 1e-9);  // the table is the free run's θ at these very times
  EXPECT_LT(worst, 1e-8);        // as the free runs above
}
