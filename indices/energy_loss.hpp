#pragma once
// Energy loss, energy-loss coefficient and pressure recovery (SPEC §4; INDICES-REFERENCE A3
// Garcia et al. 2000, A4 Garcia et al. 2003), with r = EOA / A_A. CGS forms (rho [g/cm^3], V
// [cm/s] -> dyn/cm^2) and clinical forms (V [m/s], Q [mL/s], areas [cm^2] -> mmHg).
#include "indices/ejection.hpp"
#include "indices/samples.hpp"

namespace indices {

// r = EOA / A_A [-]; EOA > 0, A_A > 0, EOA <= A_A.
double orifice_ratio(double effective_orifice_area, double aortic_area);

// EL = rho/2 V_VC^2 (1 - r)^2 [dyn/cm^2]; rho > 0, 0 < r <= 1.
double energy_loss(double rho, double vena_contracta_velocity, double orifice_ratio);

// EL = 4 V_VC^2 (1 - r)^2 with V_VC [m/s] -> [mmHg] (clinical "4"; 0 < r <= 1).
double energy_loss_mmHg(double vena_contracta_velocity_m_per_s, double orifice_ratio);

// EL = 4e-4 (Q / EOA)^2 (1 - EOA/A_A)^2 with Q [mL/s], EOA and A_A [cm^2] -> [mmHg] (the 1e-4 turns
// the cm/s of Q/EOA into m/s; the paper's eq. 26 drops it).
double energy_loss_from_flow_mmHg(double flow_rate_mL_per_s, double eoa_cm2, double aortic_area_cm2);

// EL(t) = rho/2 V_VC(t)^2 (1 - r)^2 with a fixed r (e.g. from the Doppler EOA) [dyn/cm^2].
Waveform energy_loss_waveform(double rho, const Waveform& vena_contracta_velocity, double orifice_ratio);

// EL(t) = rho/2 V_VC(t)^2 (1 - EOA(t)/A_A)^2 with a time-varying EOA (e.g. the true jet area A_jet(t),
// same samples as V_VC) [dyn/cm^2]; EL = 0 where EOA(t) <= 0 (no forward jet), EOA(t) > A_A throws.
Waveform energy_loss_waveform(double rho, const Waveform& vena_contracta_velocity,
                              const Waveform& effective_orifice_area, double aortic_area);

// Flow-weighted EL over ejection: int_ej EL Q dt / int_ej Q dt [unit of EL].
double flow_weighted_energy_loss(const Waveform& energy_loss, const Waveform& flow_rate, const Ejection& ejection);

// ELCo = EOA A_A / (A_A - EOA) [unit of the areas]; 0 < EOA < A_A (ELCo -> infinity as EOA -> A_A).
double energy_loss_coefficient(double effective_orifice_area, double aortic_area);

// PR = TPG_VC - TPG_net (= p_A - p_VC) [unit of the gradients].
double pressure_recovery(double catheter_gradient, double net_gradient);

// Theory PR = rho V_VC^2 r (1 - r) [dyn/cm^2] (Borda–Carnot control volume VC -> A); 0 < r <= 1.
double pressure_recovery_theory(double rho, double vena_contracta_velocity, double orifice_ratio);

// Theory PR = 4 V_VC^2 2 r (1 - r) with V_VC [m/s] -> [mmHg].
double pressure_recovery_theory_mmHg(double vena_contracta_velocity_m_per_s, double orifice_ratio);

}  // namespace indices
