#pragma once
// Effective orifice areas (SPEC §4, INDICES-REFERENCE A2): continuity (Doppler), Gorlin (with the
// VC and with the net gradient) and the true jet area. Planar areas are widths per unit depth on
// the full channel [cm]; map them to cm^2 by area fraction (units::to_clinical_area_cm2).
#include "indices/ejection.hpp"
#include "indices/samples.hpp"
#include "indices/units.hpp"

namespace indices {

// VTI = int_ej V dt, V a section's peak velocity [cm/s] -> [cm].
double velocity_time_integral(const Waveform& velocity, const Ejection& ejection);

// EOA = A_V VTI_V / VTI_VC [unit of A_V]; A_V, VTI_V, VTI_VC > 0. The same form with both peak or
// both mean velocities in place of the VTIs.
double continuity_area(double ventricle_area, double ventricle_vti, double vena_contracta_vti);

// Gorlin: Q / (C sqrt(dP)), Q the mean ejection flow [mL/s] (a planar cm^2/s gives cm per unit
// depth), dP the mean gradient [mmHg], C = 44.3 (units::ideal_gorlin_constant(rho) for no
// discharge coefficient) -> [cm^2]. Both Q and dP must be positive.
double gorlin_area_cm2(double mean_flow_rate_mL_per_s, double mean_gradient_mmHg, double constant = units::gorlin_constant);

// Gorlin with both gradients of SPEC §4: with TPG_VC (catheter at the VC) and TPG_net (net
// gradient, approx. ELCo per Garcia 2003) [cm^2, or cm per unit depth].
struct GorlinAreas {
  double with_vena_contracta_gradient = 0.0;
  double with_net_gradient = 0.0;
};
GorlinAreas gorlin_areas(double mean_flow_rate_mL_per_s, double mean_catheter_gradient_mmHg,
                         double mean_net_gradient_mmHg, double constant = units::gorlin_constant);

// The true jet EOA over ejection: flow-weighted mean of A_jet(t) at the VC,
// int_ej A_jet Q dt / int_ej Q dt [cm per unit depth] (weights each instant by the volume it
// ejects, so the ill-defined jet at Q -> 0 counts little).
double true_jet_area(const Waveform& vena_contracta_jet_area, const Waveform& flow_rate, const Ejection& ejection);

}  // namespace indices
