// Where the vena contracta sits (study/section_recorder.hpp, vena_contracta_x), on jet areas made
// here: the argmin by default, skipping candidates past A and without forward flow; with
// sections.vena_contracta_tolerance the centroid of the candidates weighted by
// exp(-(a - a_min)/(tol a_min)). The point of the tolerance is conditioning: two near-equal minima
// make the argmin jump from one to the other for a change of 1e-4 in the areas (the sinus case's
// flat minimum, docs/results.md), the centroid moves by a small fraction of their distance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "study/section_recorder.hpp"
#include "study/section_waves.hpp"

using namespace study;

namespace {

// Candidates at x = 2.0, 2.1, ..., 4.0 (indices 1..21), with a non-candidate section (the
// ventricle) at index 0.
SectionPlan plan_with_candidates() {
  SectionPlan plan;
  plan.x.push_back(1.0);
  for (int k = 0; k <= 20; ++k) {
    plan.x.push_back(2.0 + 0.1 * k);
    plan.candidates.push_back(k + 1);
  }
  return plan;
}

SectionsConfig sections_with(double tolerance, double aorta_x = 3.55) {
  SectionsConfig s;
  s.aorta_x = aorta_x;
  s.vena_contracta_tolerance = tolerance;
  return s;
}

// Two minima of jet area 1 at x = 2.5 and 3.0, the one at 3.0 higher by `bias` (relative), on a
// plateau of height 1 + `bump` between them; steep (slope 1 per cm) outside.
std::vector<double> two_minima(const SectionPlan& plan, double bias, double bump = 0.01) {
  std::vector<double> a(plan.x.size(), 5.0);  // the ventricle: wide, and no candidate
  for (int c : plan.candidates) {
    const double x = plan.x[c];
    if (x < 2.5 - 1e-9) a[c] = 1.0 + (2.5 - x);
    else if (x > 3.0 + 1e-9) a[c] = (1.0 + bias) * (1.0 + (x - 3.0));
    else if (x < 2.5 + 1e-9) a[c] = 1.0;
    else if (x > 3.0 - 1e-9) a[c] = 1.0 + bias;
    else a[c] = 1.0 + bump;
  }
  return a;
}

}  // namespace

TEST(VenaContracta, WithoutToleranceItIsTheArgminUpToTheAorta) {
  const SectionPlan plan = plan_with_candidates();
  std::vector<double> a = two_minima(plan, 1e-4);
  EXPECT_DOUBLE_EQ(vena_contracta_x(plan, a, sections_with(0.0)), 2.5);
  // Not the ventricle (no candidate), though its area is the least; not past A; not without flow.
  a[0] = 0.1;
  a[21] = 0.2;  // x = 4.0 > aorta_x
  a[5] = 0.0;   // x = 2.4: no forward flow
  a[6] = -1.0;  // x = 2.5: not a jet
  EXPECT_DOUBLE_EQ(vena_contracta_x(plan, a, sections_with(0.0)), 3.0);
  for (int c : plan.candidates) a[c] = 0.0;
  EXPECT_TRUE(std::isnan(vena_contracta_x(plan, a, sections_with(0.0))));
  EXPECT_TRUE(std::isnan(vena_contracta_x(plan, a, sections_with(0.01))));
}

// Two minima on a plateau 1 % above them (the sinus case's flat minimum): a change of 2e-4 in the
// areas makes the argmin jump by the distance of the minima (0.5 cm); the centroid with a 1 %
// tolerance moves by less than 2 % of it (by 0.0014 cm: the minima's weights change by 1 %, the
// plateau's four candidates between them weigh about e^-1 each), and sits between the minima.
TEST(VenaContracta, TheToleranceMovesItContinuouslyBetweenNearEqualMinima) {
  const SectionPlan plan = plan_with_candidates();
  const std::vector<double> first_lower = two_minima(plan, 1e-4), second_lower = two_minima(plan, -1e-4);
  EXPECT_DOUBLE_EQ(vena_contracta_x(plan, first_lower, sections_with(0.0)), 2.5);
  EXPECT_DOUBLE_EQ(vena_contracta_x(plan, second_lower, sections_with(0.0)), 3.0);
  const double a = vena_contracta_x(plan, first_lower, sections_with(0.01));
  const double b = vena_contracta_x(plan, second_lower, sections_with(0.01));
  EXPECT_GT(a, 2.5);
  EXPECT_LT(b, 3.0);
  EXPECT_LT(std::abs(b - a), 0.02 * 0.5) << a << " " << b;
  EXPECT_GT(b, a);  // it moves towards the minimum that became the lower one
  // Equal minima: the centroid lies midway (the dip 2.5 ... 3.0 is symmetric about 2.75).
  EXPECT_NEAR(vena_contracta_x(plan, two_minima(plan, 0.0), sections_with(0.01)), 2.75, 1e-12);
}

// Two dips beyond a bump of 25 % (far above 5 tolerances) are two minima: the vena contracta is
// in the argmin's dip (at it: the dip is one candidate wide), and it still jumps from one to the
// other when they trade places; no centroid lands on the bump between them.
TEST(VenaContracta, TwoDipsApartStayTwoMinima) {
  const SectionPlan plan = plan_with_candidates();
  EXPECT_DOUBLE_EQ(vena_contracta_x(plan, two_minima(plan, 1e-4, 0.25), sections_with(0.01)), 2.5);
  EXPECT_DOUBLE_EQ(vena_contracta_x(plan, two_minima(plan, -1e-4, 0.25), sections_with(0.01)), 3.0);
  // A candidate without forward flow inside the dip ends it there.
  std::vector<double> a = two_minima(plan, 1e-4);
  a[8] = 0.0;  // x = 2.7
  EXPECT_LT(vena_contracta_x(plan, a, sections_with(0.01)), 2.7);
}

// A tolerance far below the gaps between the areas gives the argmin back (the weights of the other
// candidates are exp(-0.1/1e-6)); a single sharp minimum stays put under any tolerance in range.
TEST(VenaContracta, ASmallToleranceIsTheArgmin) {
  const SectionPlan plan = plan_with_candidates();
  const std::vector<double> a = two_minima(plan, 0.05);
  EXPECT_DOUBLE_EQ(vena_contracta_x(plan, a, sections_with(1e-6)), 2.5);
  std::vector<double> sharp(plan.x.size(), 10.0);
  for (int c : plan.candidates) sharp[c] = 1.0 + 10.0 * std::abs(plan.x[c] - 2.7);
  EXPECT_NEAR(vena_contracta_x(plan, sharp, sections_with(0.1)), 2.7, 1e-3);
}

namespace {

// Waveforms of two steps per section, each value an affine function of the section's x.
std::vector<SectionWaves> affine_waves(const SectionPlan& plan) {
  std::vector<SectionWaves> w(plan.x.size());
  for (std::size_t s = 0; s < plan.x.size(); ++s) {
    const double x = plan.x[s];
    for (double t : {0.0, 1.0}) {
      for (auto [wave, value] : {std::pair{&w[s].flow_rate, 10 - x}, {&w[s].mean_pressure, 100 - 7 * x + t},
                                 {&w[s].peak_velocity, 3 * x + t}, {&w[s].jet_area, 2 - 0.25 * x * (1 + t)},
                                 {&w[s].energy_flux, x * x}}) {
        wave->t.push_back(t);
        wave->values.push_back(value);
      }
    }
  }
  return w;
}

}  // namespace

// Between candidates the waveforms are the linear interpolant (exact for affine data: the error
// bound is 1e-14 of round-off); at a candidate they are that section's, bit for bit; outside the
// candidates they are the nearest end's (clipped, as the shifted sections are).
TEST(VenaContractaWaves, BetweenCandidatesTheWaveformsAreInterpolated) {
  const SectionPlan plan = plan_with_candidates();
  const std::vector<SectionWaves> w = affine_waves(plan);
  const SectionWaves between = waves_at(plan, w, 2.537);
  EXPECT_NEAR(between.mean_pressure.values[1], 100 - 7 * 2.537 + 1, 1e-12);
  EXPECT_NEAR(between.peak_velocity.values[0], 3 * 2.537, 1e-12);
  EXPECT_NEAR(between.jet_area.values[1], 2 - 0.5 * 2.537, 1e-12);
  EXPECT_NEAR(between.flow_rate.values[0], 10 - 2.537, 1e-12);
  // x^2 is not affine: the chord between 2.5 and 2.6 lies above it.
  EXPECT_NEAR(between.energy_flux.values[0], 2.5 * 2.5 + (2.6 * 2.6 - 2.5 * 2.5) * 0.37, 1e-12);
  const SectionWaves at = waves_at(plan, w, plan.x[8]);
  EXPECT_EQ(at.peak_velocity.values, w[8].peak_velocity.values);
  EXPECT_EQ(at.energy_flux.values, w[8].energy_flux.values);
  EXPECT_EQ(waves_at(plan, w, 1.5).mean_pressure.values, w[1].mean_pressure.values);
  EXPECT_EQ(waves_at(plan, w, 9.0).mean_pressure.values, w[21].mean_pressure.values);
}

// The envelope up to A = 3.55 (candidates 2.0 ... 3.5): the highest peak velocity (at 3.5), the
// lowest mean pressure (at 3.5), the smallest positive jet area (at 3.5), at every step, never a
// candidate past A (made faster, lower and narrower than any); no flow rate or energy flux of its
// own; a NaN sample makes the step's extrema NaN.
TEST(VenaContractaWaves, TheEnvelopeIsTheExtremumOverTheCandidatesUpToTheAorta) {
  const SectionPlan plan = plan_with_candidates();
  std::vector<SectionWaves> w = affine_waves(plan);
  w[3].peak_velocity.values[1] = 50.0;  // x = 2.2, the fastest at the second step only
  w[16].jet_area.values[0] = 0.0;       // x = 3.5: no forward flow at the first step
  for (int past = 17; past <= 21; ++past) {  // x = 3.6 ... 4.0, past A
    w[past].peak_velocity.values.assign(2, 1e3);
    w[past].mean_pressure.values.assign(2, -1e3);
    w[past].jet_area.values.assign(2, 1e-3);
  }
  const SectionWaves e = envelope_of(plan, w, 3.55);
  EXPECT_DOUBLE_EQ(e.peak_velocity.values[0], 3 * 3.5);
  EXPECT_DOUBLE_EQ(e.peak_velocity.values[1], 50.0);
  EXPECT_DOUBLE_EQ(e.mean_pressure.values[0], 100 - 7 * 3.5);
  EXPECT_DOUBLE_EQ(e.jet_area.values[0], 2 - 0.25 * 3.4);
  EXPECT_DOUBLE_EQ(e.jet_area.values[1], 2 - 0.5 * 3.5);
  EXPECT_TRUE(std::isnan(e.flow_rate.values[0]) && std::isnan(e.energy_flux.values[1]));
  std::vector<SectionWaves> undefined = w;
  undefined[5].mean_pressure.values[1] = std::numeric_limits<double>::quiet_NaN();
  const SectionWaves n = envelope_of(plan, undefined, 3.55);
  EXPECT_DOUBLE_EQ(n.peak_velocity.values[0], 3 * 3.5);
  EXPECT_TRUE(std::isnan(n.peak_velocity.values[1]) && std::isnan(n.mean_pressure.values[1]));
  for (SectionWaves& s : w) s.jet_area.values.assign(2, -1.0);
  EXPECT_DOUBLE_EQ(envelope_of(plan, w, 3.55).jet_area.values[0], 0.0);
}
