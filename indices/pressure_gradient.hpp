#pragma once
// Transvalvular pressure gradients (SPEC §4, INDICES-REFERENCE A1): catheter p_V - p_VC, net
// p_V - p_A, Doppler rho/2 (V_VC^2 - V_V^2) and the simplified clinical 4 V_VC^2. Instantaneous
// values are waveforms on the common time samples; "mean" is the ejection mean of the
// instantaneous value (not of a mean velocity), "peak" its maximum over ejection.
#include "indices/ejection.hpp"
#include "indices/samples.hpp"

namespace indices {

// p_V(t) - p_VC(t), section-mean pressures [dyn/cm^2]. Contains the inertial term rho dQ/dt x length:
// prefer its ejection mean.
Waveform catheter_gradient(const Waveform& ventricle_pressure, const Waveform& vena_contracta_pressure);

// p_V(t) - p_A(t), A after pressure recovery [dyn/cm^2].
Waveform net_gradient(const Waveform& ventricle_pressure, const Waveform& aorta_pressure);

// rho/2 (V_VC(t)^2 - V_V(t)^2), V the sections' peak velocities [cm/s], rho [g/cm^3] -> [dyn/cm^2].
Waveform doppler_gradient(double rho, const Waveform& ventricle_peak_velocity,
                          const Waveform& vena_contracta_peak_velocity);

// 4 V_VC(t)^2 with V_VC converted cm/s -> m/s [mmHg] (the clinical form; 6.7 % above rho/2 V^2 at rho = 1).
Waveform simplified_doppler_gradient_mmHg(const Waveform& vena_contracta_peak_velocity);

// The waveform converted dyn/cm^2 -> mmHg (/ 1333.22).
Waveform to_mmHg(const Waveform& pressure);

// Inputs of all the gradients: section-mean pressures [dyn/cm^2] and section peak velocities
// [cm/s] at V, VC and A, all on the same time samples (the last cycle), and rho [g/cm^3].
struct GradientInputs {
  Waveform ventricle_pressure, vena_contracta_pressure, aorta_pressure;
  Waveform ventricle_peak_velocity, vena_contracta_peak_velocity;
  double rho = 1.0;
};

// Every gradient's ejection mean and peak, in mmHg (SPEC §4: report both Doppler forms).
struct PressureGradients {
  MeanAndPeak tpg_catheter_mmHg;           // p_V - p_VC
  MeanAndPeak tpg_net_mmHg;                // p_V - p_A
  MeanAndPeak tpg_doppler_mmHg;            // rho/2 (V_VC^2 - V_V^2)
  MeanAndPeak tpg_doppler_simplified_mmHg; // 4 V_VC^2 [m/s]
};

// The four gradients over `ejection` [mmHg]; throws std::invalid_argument on malformed inputs.
PressureGradients pressure_gradients(const GradientInputs& inputs, const Ejection& ejection);

}  // namespace indices
