// Long: the body-fitted reference of the fixed leaflet under the paper's pulse (issue 10, part 2,
// "unsteady Navier–Stokes at a fixed angle"): θ = 45°, the default study's channel, pulse, dt = 2e-3
// and BDF2 (the SPEC's semi-implicit step), first cycle from rest, on h = 1/32, 1/(32 √2), 1/64
// (ratio √2). Printed: reference.json's quantities (docs/results.md) per level over the pulse's
// forward phase [0, t2 = 0.4] and over the whole cycle. Asserted: discrete mass (Q_in = Q_out every
// step); over the forward phase the two finest levels agree within 0.1 % in every quantity
// (measured: at most 1.3e-4), the coarsest one farther from the finest than that (1/32: the
// dissipation of the ramp down is 75 % too high). Over the whole cycle the ladder has not
// converged (the dissipation 1016 / 1099 / 837 erg/cm): printed, not asserted.
//
// At h = 1/16 the reference diverges at the inlet at t = 0.26 (docs/validation.md, "The fixed
// leaflet under the pulse"), hence the ladder from 1/32.
//
// Reproduce (one core; the 1/64 level's cycle took 549 s with another job on the other core, the
// 1/(32 sqrt 2) and 1/64 levels together 75 minutes before 2026-12-25's faster step, docs/performance.md
// "The body-fitted reference's step"):
//   OPENBLAS_NUM_THREADS=1 build/tests/test_bodyfitted_pulse_long
// Other ladders (ratio √2 between levels, coarse to fine), angles and spans, for measurements:
//   AVS_PULSE_LEVELS=64,90.5097,128 AVS_PULSE_THETA=45 AVS_PULSE_T_END=0.8 \
//   AVS_PULSE_CSV=/tmp/pulse OPENBLAS_NUM_THREADS=1 build/tests/test_bodyfitted_pulse_long
// (AVS_PULSE_CSV: each level's series as <prefix>_<1/h>.csv: t, Q, P_visc, P_in, F_x, M.) The
// assertions hold the default ladder's measured behaviour; with other levels only mass and the
// finest pair's agreement over the forward phase are asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <map>
#include <string>
#include <vector>

#include "engine/bodyfitted/body_fitted.hpp"
#include "engine/fluid/pressure_pulse.hpp"

namespace {

using namespace engine::bodyfitted;

double trapezoid(const std::vector<double>& t, const std::vector<double>& v) {
  double s = 0;
  for (std::size_t k = 1; k < t.size(); ++k) s += 0.5 * (t[k] - t[k - 1]) * (v[k] + v[k - 1]);
  return s;
}

// ∫ max(q, 0) dt with the zero crossings interpolated (indices::ejection_integral's rule).
double forward(const std::vector<double>& t, const std::vector<double>& q) {
  double s = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double a = q[k - 1], b = q[k], dt = t[k] - t[k - 1];
    if (a >= 0 && b >= 0) s += 0.5 * dt * (a + b);
    else if (a > 0 && b < 0) s += 0.5 * dt * a * a / (a - b);
    else if (a < 0 && b > 0) s += 0.5 * dt * b * b / (b - a);
  }
  return s;
}

struct Window {
  const char* name;
  double begin, end;
};

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

std::vector<double> levels() {
  const char* v = std::getenv("AVS_PULSE_LEVELS");
  if (!v) return {32.0, 32.0 * std::sqrt(2.0), 64.0};
  std::vector<double> out;
  std::stringstream in(v);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::atof(item.c_str()));
  return out;
}

TEST(BodyFittedPulse, FirstCycleLadderAt45Degrees) {
  const bool default_ladder = !std::getenv("AVS_PULSE_LEVELS") && !std::getenv("AVS_PULSE_THETA");
  const double theta = env_or("AVS_PULSE_THETA", 45.0), t_end = env_or("AVS_PULSE_T_END", 0.8);
  const char* csv = std::getenv("AVS_PULSE_CSV");
  const std::vector<std::string> names{"Q_max",    "forward_volume", "net_volume", "pressure_work", "dissipation",
                                       "F_x_mean", "F_x_max",        "M_mean",     "M_max"};
  const Window windows[] = {{"forward phase [0, 0.4]", 0.0, 0.4}, {"from rest to t_end", 0.0, t_end}};
  std::map<std::string, std::vector<double>> ladder[2];
  const std::vector<double> ladder_levels = levels();
  ASSERT_GE(ladder_levels.size(), 1u);
  for (double n : ladder_levels) {
    BodyFittedCase c;
    c.mesh.theta_deg = theta;
    c.mesh.h = 1.0 / n;
    c.convection = true;
    c.inlet_pressure_t = engine::PaperPulse{};
    c.t_end = t_end;
    c.dt = 2e-3;
    c.time_scheme = engine::TimeScheme::bdf2;
    const BodyFittedResult r = solve_body_fitted_fixed_leaflet(c);
    // the steps dt .. 0.8, as reference.json integrates them (series.csv has no row at t = 0)
    std::vector<double> t, q, pv, pin, fx, m;
    for (const BodyFittedLoads& l : r.history) {
      EXPECT_NEAR(l.Q, l.Q_out, 1e-9 * 14.0) << l.t;  // 14: about the largest Q
      t.push_back(l.t), q.push_back(l.Q), pv.push_back(l.P_visc), pin.push_back(l.P_in), fx.push_back(l.F_x),
          m.push_back(l.M);
    }
    std::printf("h = 1/%.2f, theta %g: %d vertices, %d unknowns, %.0f s (%ld factorisations, %ld GMRES iterations)\n",
                n, theta, r.vertices, r.unknowns, r.seconds_solve, r.linear.factorisations, r.linear.gmres_iterations);
    const auto burst = std::max_element(pv.begin(), pv.end());
    std::printf("  largest P_visc %.6g at t = %.3f\n", *burst, t[burst - pv.begin()]);
    if (csv) {
      const std::string path = std::string(csv) + "_" + std::to_string(std::lround(n)) + ".csv";
      if (FILE* f = std::fopen(path.c_str(), "w")) {
        std::fprintf(f, "t,Q,P_visc,P_in,F_x,M\n");
        for (std::size_t k = 0; k < t.size(); ++k)
          std::fprintf(f, "%.6f,%.10g,%.10g,%.10g,%.10g,%.10g\n", t[k], q[k], pv[k], pin[k], fx[k], m[k]);
        std::fclose(f);
      }
    }
    for (int w = 0; w < 2; ++w) {
      std::vector<double> tw, qw, pvw, pinw, fxw, mw;
      for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] >= windows[w].begin - 1e-9 && t[k] <= windows[w].end + 1e-9)
          tw.push_back(t[k]), qw.push_back(q[k]), pvw.push_back(pv[k]), pinw.push_back(pin[k]), fxw.push_back(fx[k]),
              mw.push_back(m[k]);
      const double span = tw.back() - tw.front();
      const std::vector<double> values{*std::max_element(qw.begin(), qw.end()), forward(tw, qw), trapezoid(tw, qw),
                                       trapezoid(tw, pinw), trapezoid(tw, pvw), trapezoid(tw, fxw) / span,
                                       *std::max_element(fxw.begin(), fxw.end()), trapezoid(tw, mw) / span,
                                       *std::max_element(mw.begin(), mw.end())};
      std::printf("  %s:", windows[w].name);
      for (std::size_t k = 0; k < names.size(); ++k) {
        ladder[w][names[k]].push_back(values[k]);
        std::printf(" %s %.6g", names[k].c_str(), values[k]);
      }
      std::printf("\n");
    }
    std::fflush(stdout);
  }
  const std::size_t last = ladder_levels.size() - 1;
  if (last == 0) return;  // one level: its series and windows only
  for (int w = 0; w < 2; ++w) {
    std::printf("%s:\n", windows[w].name);
    for (const auto& name : names) {
      const std::vector<double>& f = ladder[w][name];
      const Extrapolation e = richardson(f, std::sqrt(2.0));
      std::printf("  %s:", name.c_str());
      for (double v : f) std::printf(" %.6g", v);
      std::printf(", last change %+.3f %%, order %.2f, Richardson %.6g\n", 100 * (f[last] - f[last - 1]) / std::abs(f[last - 1]),
                  e.asymptotic ? e.order : NAN, e.asymptotic ? e.value : NAN);
      if (w == 0 && t_end >= 0.4) {
        EXPECT_LT(std::abs(f[last] - f[last - 1]), 1e-3 * std::abs(f[last])) << name;
      }
    }
  }
  if (default_ladder)
    EXPECT_GT(std::abs(ladder[0]["dissipation"][0] - ladder[0]["dissipation"][2]),
              1e-3 * ladder[0]["dissipation"][2]);
}

}  // namespace
