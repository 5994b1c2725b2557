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
// Reproduce (about 100 minutes on the 2-core machine, one core):
//   OPENBLAS_NUM_THREADS=1 build/tests/test_bodyfitted_pulse_long
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

TEST(BodyFittedPulse, FirstCycleLadderAt45Degrees) {
  const std::vector<std::string> names{"Q_max",    "forward_volume", "net_volume", "pressure_work", "dissipation",
                                       "F_x_mean", "F_x_max",        "M_mean",     "M_max"};
  const Window windows[] = {{"forward phase [0, 0.4]", 0.0, 0.4}, {"first cycle [0, 0.8]", 0.0, 0.8}};
  std::map<std::string, std::vector<double>> ladder[2];
  for (double n : {32.0, 32.0 * std::sqrt(2.0), 64.0}) {
    BodyFittedCase c;
    c.mesh.theta_deg = 45.0;
    c.mesh.h = 1.0 / n;
    c.convection = true;
    c.inlet_pressure_t = engine::PaperPulse{};
    c.t_end = 0.8;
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
    std::printf("h = 1/%.2f: %d vertices, %d unknowns, %.0f s\n", n, r.vertices, r.unknowns, r.seconds_solve);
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
  for (int w = 0; w < 2; ++w) {
    std::printf("%s:\n", windows[w].name);
    for (const auto& name : names) {
      const std::vector<double>& f = ladder[w][name];
      const Extrapolation e = richardson(f, std::sqrt(2.0));
      std::printf("  %s: %.6g / %.6g / %.6g, last change %+.3f %%, order %.2f, Richardson %.6g\n", name.c_str(), f[0],
                  f[1], f[2], 100 * (f[2] - f[1]) / std::abs(f[1]), e.asymptotic ? e.order : NAN,
                  e.asymptotic ? e.value : NAN);
      if (w == 0) {
        EXPECT_LT(std::abs(f[2] - f[1]), 1e-3 * std::abs(f[2])) << name;
      }
    }
  }
  EXPECT_GT(std::abs(ladder[0]["dissipation"][0] - ladder[0]["dissipation"][2]),
            1e-3 * ladder[0]["dissipation"][2]);
}

}  // namespace
