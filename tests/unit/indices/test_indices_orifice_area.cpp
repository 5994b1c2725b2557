// Effective orifice areas (SPEC §4, INDICES-REFERENCE A2, A4): continuity on a top-hat jet, Gorlin
// with the ideal and the 44.3 constants, Gorlin with the net gradient = ELCo in the Borda–Carnot model.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "indices/energy_loss.hpp"
#include "indices/orifice_area.hpp"
#include "indices/section_quantities.hpp"
#include "indices/units.hpp"
#include "profiles.hpp"

namespace indices {
namespace {

using testing::sampled_profile;
using testing::sampled_waveform;
constexpr double pi = std::numbers::pi;
// Rounding on O(1-1e3) values after a few thousand operations (relative).
constexpr double rounding = 1e-12;

TEST(OrificeArea, ContinuityOnATopHatJetGivesTheJetWidth) {
  // Ventricle: flat u = V_V on W = 2. VC: top hat u = V_VC on |y| < b/2, 0 elsewhere, with the same
  // flow rate (V_VC = V_V W / b). Continuity A_V V_V / V_VC = b; here the peak velocities are the
  // means of flat profiles. The VC jump is a ramp of eps = 1e-9, whose triangle adds U eps to Q:
  // tolerance 10 eps.
  const double width = 2.0, b = 0.5, ventricle_velocity = 10.0, eps = 1e-9;
  const double jet_velocity = ventricle_velocity * width / b;
  const SectionQuantities ventricle = section_quantities(sampled_profile(-1.0, 1.0, 9, [&](double) { return ventricle_velocity; }));
  SectionProfile vena_contracta;
  for (double y : {-1.0, -0.5 * b - eps, -0.5 * b, 0.5 * b, 0.5 * b + eps, 1.0}) {
    vena_contracta.y.push_back(y);
    vena_contracta.ux.push_back(std::abs(y) <= 0.5 * b ? jet_velocity : 0.0);
    vena_contracta.p.push_back(0.0);
  }
  const SectionQuantities jet = section_quantities(vena_contracta);
  EXPECT_NEAR(jet.flow_rate, ventricle.flow_rate, 10.0 * eps * jet_velocity);
  EXPECT_NEAR(continuity_area(ventricle.width, ventricle.peak_velocity, jet.peak_velocity), b, rounding);
  EXPECT_NEAR(jet.jet_area, b, 10.0 * eps);
}

TEST(OrificeArea, ContinuityWithVelocityTimeIntegrals) {
  // V_V = 20 sin, V_VC = 80 sin over the ejection of Q = sin: VTI_V / VTI_VC = 1/4 exactly (both
  // trapezoid sums scale the same samples), so EOA = A_V / 4 to rounding.
  const auto s = [](double t) { return std::sin(2 * pi * t); };
  const Waveform flow = sampled_waveform(0.0, 1.0, 1000, s);
  const Waveform ventricle = sampled_waveform(0.0, 1.0, 1000, [&](double t) { return 20.0 * s(t); });
  const Waveform jet = sampled_waveform(0.0, 1.0, 1000, [&](double t) { return 80.0 * s(t); });
  const Ejection ejection = find_ejection(flow);
  const double vti_jet = velocity_time_integral(jet, ejection);
  EXPECT_NEAR(vti_jet, 80.0 / pi, 1e-4);  // int_0^{1/2} 80 sin(2 pi t) dt = 80/pi; trapezoid O(dt^2)
  EXPECT_NEAR(continuity_area(2.0, velocity_time_integral(ventricle, ejection), vti_jet), 0.5, rounding);
}

TEST(OrificeArea, GorlinIdealConstantRecoversTheAreaAnd44Point3ReadsHigh) {
  // A jet of area A = 1.2 cm^2 at V = 300 cm/s: Q = 360 mL/s, dP = rho/2 V^2 in mmHg (rho = 1).
  // With the ideal constant sqrt(2 * 1333.22 / rho), Gorlin returns A exactly (to rounding); with
  // 44.3 it returns A / 0.858 (its discharge coefficient, A2).
  const double rho = 1.0, area = 1.2, velocity = 300.0;
  const double flow = area * velocity;
  const double gradient_mmHg = units::to_mmHg(0.5 * rho * velocity * velocity);
  EXPECT_NEAR(gorlin_area_cm2(flow, gradient_mmHg, units::ideal_gorlin_constant(rho)), area, rounding * area);
  const double clinical = gorlin_area_cm2(flow, gradient_mmHg);
  EXPECT_NEAR(clinical, area / units::gorlin_discharge_coefficient(rho), rounding * area);
  EXPECT_NEAR(area / clinical, 0.858, 5e-4);  // A2 states 0.858 to 3 digits
}

TEST(OrificeArea, GorlinWithTheNetGradientIsTheEnergyLossCoefficient) {
  // Borda–Carnot model with V_V = V_A (A3–A4): TPG_net = EL = rho/2 V_VC^2 (1 - r)^2, Q = EOA V_VC.
  // Gorlin with the ideal constant and the net gradient: Q / sqrt(2 EL / rho) = EOA / (1 - r) = ELCo
  // (exact in the model); with TPG_VC = rho/2 V_VC^2 (V_V -> 0) it returns EOA itself.
  const double rho = 1.0, eoa = 1.0, aortic_area = 5.0, velocity = 400.0;
  const double r = orifice_ratio(eoa, aortic_area);
  const double net_mmHg = units::to_mmHg(energy_loss(rho, velocity, r));
  const double vena_contracta_mmHg = units::to_mmHg(0.5 * rho * velocity * velocity);
  const GorlinAreas areas = gorlin_areas(eoa * velocity, vena_contracta_mmHg, net_mmHg, units::ideal_gorlin_constant(rho));
  EXPECT_NEAR(areas.with_vena_contracta_gradient, eoa, rounding);
  EXPECT_NEAR(areas.with_net_gradient, energy_loss_coefficient(eoa, aortic_area), rounding);
  EXPECT_GT(areas.with_net_gradient, areas.with_vena_contracta_gradient);  // the catheter/Doppler discrepancy
}

TEST(OrificeArea, TrueJetAreaIsFlowWeighted) {
  // A_jet(t) = 0.4 + 0.2 t over the ejection of Q = sin(2 pi t) on (0, 1/2): flow-weighted mean
  // 0.4 + 0.2 int t sin / int sin = 0.4 + 0.2 (1/(4 pi)) / (1/pi) = 0.45. Trapezoid: tolerance 1e-5.
  const Waveform flow = sampled_waveform(0.0, 1.0, 2000, [](double t) { return std::sin(2 * pi * t); });
  const Waveform jet = sampled_waveform(0.0, 1.0, 2000, [](double t) { return 0.4 + 0.2 * t; });
  EXPECT_NEAR(true_jet_area(jet, flow, find_ejection(flow)), 0.45, 1e-5);
}

}  // namespace
}  // namespace indices
