// Long: mesh-refinement study of the fixed leaflet in steady Stokes (issue "The embedded
// valve"; SPEC §2 "What to expect of this method"). θ = 90, 45, 20, 10 degrees, p_in = 500,
// h = 1/16, 1/32, 1/64, 1/128 (1/128: ~99k vertices, a few seconds per solve). Per angle it
// prints Q, P_visc, F_x, F_y, M and the leakage S(p, p)/(p_in Q) at every level, the observed
// order p = log2((f1 - f2)/(f2 - f3)) of each three consecutive levels and, only where the three
// finest levels are asymptotic (monotone differences with ratio > 1), the Richardson value
// f3 + (f3 - f2)/(ratio - 1); otherwise "not asymptotic".
//
// Asserted is only what is robust (see docs/validation.md, "Embedded valve"): the kinematic
// constraint and the discrete power identity at every level, the conditioning of the multiplier
// block, the leakage decreasing with h, and the flow rate of open leaflets settled to 1 % (its
// differences do not shrink monotonically at every angle, see below). Load orders and extrapolated loads are printed, not asserted: SPEC §2
// says the moment of open, near-wall leaflets converges extremely slowly (no asymptotic range at
// these meshes), and the triangulation pattern alone moves loads by a few percent.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/fixed_leaflet.hpp"

namespace {

constexpr std::array<int, 4> kCellsPerUnit{16, 32, 64, 128};  // h = 1/n
constexpr std::array<double, 4> kAngles{90.0, 45.0, 20.0, 10.0};
constexpr double kInletPressure = 500.0;

struct Level {
  int n = 0;
  int vertices = 0;
  double seconds = 0;
  test_support::FixedLeafletResult r;
};

// Differences below 1e-9 of the quantity's scale are treated as zero: the direct solve is only
// accurate to ~1e-8 relative at h = 1/128 (see the power-identity comment below), so smaller
// differences carry no discretisation information (e.g. F_y of the 90° leaflet, ~1e-7 |F|).
bool at_round_off(double d, double scale) { return std::abs(d) <= 1e-9 * scale; }

// Observed order of three consecutive levels, or NaN where the differences are not monotone
// (ratio <= 0) or at round-off.
double observed_order(double f1, double f2, double f3, double scale) {
  const double d1 = f1 - f2, d2 = f2 - f3;
  if (at_round_off(d1, scale) || at_round_off(d2, scale)) return NAN;
  const double ratio = d1 / d2;
  return ratio > 0 ? std::log2(ratio) : NAN;
}

std::string format_order(double p) {
  char buf[32];
  if (std::isnan(p)) return "n/m";  // non-monotone differences (or round-off)
  std::snprintf(buf, sizeof buf, "%.2f", p);
  return buf;
}

// Richardson extrapolation from the three finest levels f1, f2, f3 where they are asymptotic
// (monotone differences, ratio > 1); otherwise "not asymptotic". The extrapolated value is
// additionally marked as confirmed when the coarser triple gives the same order within 0.25
// (an independent check that the finest triple is in the asymptotic range), else unconfirmed.
std::string format_extrapolation(double f0, double f1, double f2, double f3, double scale) {
  const double d1 = f1 - f2, d2 = f2 - f3;
  if (at_round_off(d1, scale) || at_round_off(d2, scale)) return "not asymptotic (differences at round-off)";
  const double ratio = d1 / d2;
  if (!(ratio > 1.0)) return "not asymptotic";
  const double order = std::log2(ratio);
  const double coarse_order = observed_order(f0, f1, f2, scale);
  const bool confirmed = !std::isnan(coarse_order) && std::abs(coarse_order - order) <= 0.25;
  char buf[128];
  const double extrapolated = f3 + (f3 - f2) / (ratio - 1.0);
  std::snprintf(buf, sizeof buf, "%.6g (order %.2f, %+.2f %% of finest; %s)", extrapolated, order,
                100.0 * (extrapolated - f3) / std::abs(f3),
                confirmed ? "coarser triple agrees" : "order NOT confirmed by the coarser triple");
  return buf;
}

}  // namespace

TEST(FixedLeafletLong, RefinementStudyAtFourAngles) {
  for (double theta : kAngles) {
    std::vector<Level> levels;
    for (int n : kCellsPerUnit) {
      Level level;
      level.n = n;
      engine::ChannelMeshParams mp;
      mp.h = 1.0 / n;
      level.vertices = engine::make_half_channel(mp).num_vertices();
      const auto t0 = std::chrono::steady_clock::now();
      level.r = test_support::fixed_leaflet_stokes(1.0 / n, theta, 1.5, kInletPressure);
      level.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      levels.push_back(level);
    }

    std::printf("\n=== theta = %.0f deg, p_in = %.0f, spacing 1.5 h ===\n", theta, kInletPressure);
    std::printf("%-7s %7s %4s %9s %11s %11s %11s %11s %11s %11s %10s %9s %6s\n", "h", "verts", "N", "cond", "Q",
                "P_visc", "F_x", "F_y", "M", "S/(pQ)", "kin/umax", "identity", "sec");
    for (const Level& l : levels) {
      const auto& r = l.r;
      std::printf("1/%-5d %7d %4d %9.2e %11.5f %11.4f %11.4f %11.4e %11.4f %11.4e %10.1e %9.1e %6.1f\n", l.n,
                  l.vertices, r.points, r.conditioning, r.flow_rate, r.viscous, r.force.x(), r.force.y(),
                  r.moment, r.stabilisation / r.inlet_power, r.max_kinematic_error / r.max_velocity,
                  (r.inlet_power - r.viscous - r.stabilisation) / r.inlet_power, l.seconds);
    }

    using Result = test_support::FixedLeafletResult;
    struct Quantity {
      const char* name;
      double (*get)(const Result&);
      double (*scale)(const Result&);  // for the round-off test of differences
    };
    const Quantity quantities[] = {
        {"Q", [](const Result& r) { return r.flow_rate; }, [](const Result& r) { return std::abs(r.flow_rate); }},
        {"P_visc", [](const Result& r) { return r.viscous; }, [](const Result& r) { return std::abs(r.viscous); }},
        {"F_x", [](const Result& r) { return r.force.x(); }, [](const Result& r) { return r.force.norm(); }},
        {"F_y", [](const Result& r) { return r.force.y(); }, [](const Result& r) { return r.force.norm(); }},
        {"M", [](const Result& r) { return r.moment; }, [](const Result& r) { return std::abs(r.moment); }},
        {"S/(pQ)", [](const Result& r) { return r.stabilisation / r.inlet_power; },
         [](const Result& r) { return r.stabilisation / r.inlet_power; }},
    };
    std::printf("%-7s %-10s %-10s %s\n", "", "p(16-64)", "p(32-128)", "Richardson from 1/32, 1/64, 1/128");
    for (const Quantity& q : quantities) {
      std::vector<double> f;
      for (const Level& l : levels) f.push_back(q.get(l.r));
      const double scale = q.scale(levels.back().r);
      std::printf("%-7s %-10s %-10s %s\n", q.name, format_order(observed_order(f[0], f[1], f[2], scale)).c_str(),
                  format_order(observed_order(f[1], f[2], f[3], scale)).c_str(),
                  format_extrapolation(f[0], f[1], f[2], f[3], scale).c_str());
    }

    for (std::size_t i = 0; i < levels.size(); ++i) {
      const auto& r = levels[i].r;
      const int n = levels[i].n;
      // Kinematics: the constraint rows are solved by a direct LU; 1e-10 of the largest velocity
      // is far above round-off (1e-13) and far below any discretisation effect.
      EXPECT_LT(r.max_kinematic_error, 1e-10 * r.max_velocity) << theta << " h = 1/" << n;
      // Discrete power identity p_in Q = P_visc + S(p, p) (steady Stokes, u_Σ = 0, so the
      // constraint power vanishes): exact up to the linear solve, so 1e-9 relative. MEASURED TO
      // FAIL for near-wall leaflets on fine meshes (20° at 1/64: 1.2e-9; 10° at 1/128: 2.9e-8):
      // the augmented system is solved by one plain UMFPACK LU solve (UmfpackLu::solve sets
      // IRSTEP = 0), whose relative residual is 4.5e-7 there; one step of iterative refinement
      // in a throwaway probe brought it to 1e-13 and the identity to 3e-14 (Q moved by 3e-8
      // relative). Kept at 1e-9: the defect is the solve's accuracy, not the discretisation.
      EXPECT_NEAR(r.inlet_power, r.viscous + r.stabilisation, 1e-9 * r.inlet_power) << theta << " h = 1/" << n;
      EXPECT_NEAR(r.constraint_power, 0.0, 1e-9 * r.inlet_power) << theta << " h = 1/" << n;
      // Multiplier block far from singular (SPEC §2: spacing ~1 h once gave condition 1e17 with
      // garbage forces). 1e6 is a generous guard, not a measured bound.
      EXPECT_LT(r.conditioning, 1e6) << theta << " h = 1/" << n;
      if (i == 0) continue;
      const auto& c = levels[i - 1].r;
      // Leakage S/(p_in Q) decreases with h at every angle (the stabilisation leak through the
      // leaflet scales like alpha h Δp/η). Strict decrease, no tolerance: the expected drop per
      // halving is a large fraction of the value.
      EXPECT_LT(r.stabilisation / r.inlet_power, c.stabilisation / c.inlet_power) << theta << " h = 1/" << n;
    }
    // Flow rate. The brief of this study expected "Q converging, differences shrinking" at every
    // angle; the measured differences do NOT shrink monotonically at 90° (Q(1/32) < Q(1/64)) nor
    // at 20° (|Q(1/64) - Q(1/128)| > |Q(1/32) - Q(1/64)|): the cut pattern of the leaflet and the
    // point set change with h (SPEC §2: the triangulation pattern alone moves results by a few
    // percent), and at 90° Q is dominated by the stabilisation leak. What is robust is SPEC §2's
    // "the flow rate of open leaflets is easy": for θ <= 45° the last refinement changes Q by
    // less than 1 % (measured <= 0.55 %). At 90° only the leakage decrease above is asserted.
    if (theta <= 45.0) {
      const double q_fine = levels[levels.size() - 1].r.flow_rate, q_prev = levels[levels.size() - 2].r.flow_rate;
      EXPECT_LT(std::abs(q_fine - q_prev), 0.01 * q_fine) << theta;
    }
  }
}
