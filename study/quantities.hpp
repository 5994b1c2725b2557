#pragma once
// The names of every per-case quantity the study reports (indices.json, summary.json/csv) and
// that a protocol's `checks` may rank. One list, so that the protocol reader, the summary and
// the reports agree. docs/results.md gives each one's definition and unit.
#include <array>
#include <string_view>

namespace study {

struct QuantityInfo {
  std::string_view key;
  std::string_view unit;      // simulation (CGS) unit of "value"
  std::string_view clinical;  // clinical unit of "clinical" ("" when none)
  std::string_view label;     // short human label (plots, tables)
};

inline constexpr std::array<QuantityInfo, 26> kQuantities{{
    // truth
    {"el_true", "dyn/cm^2", "mmHg", "true energy loss (mechanical energy flux V -> A per ejected volume)"},
    {"dissipation_cycle", "erg/cm", "", "viscous dissipation over the last cycle, whole domain"},
    // pressure gradients
    {"tpg_catheter_mean", "dyn/cm^2", "mmHg", "catheter TPG p_V - p_VC, ejection mean"},
    {"tpg_catheter_peak", "dyn/cm^2", "mmHg", "catheter TPG p_V - p_VC, ejection peak"},
    {"tpg_net_mean", "dyn/cm^2", "mmHg", "net TPG p_V - p_A, ejection mean"},
    {"tpg_net_peak", "dyn/cm^2", "mmHg", "net TPG p_V - p_A, ejection peak"},
    {"tpg_doppler_mean", "dyn/cm^2", "mmHg", "Doppler TPG rho/2 (V_VC^2 - V_V^2), ejection mean"},
    {"tpg_doppler_peak", "dyn/cm^2", "mmHg", "Doppler TPG rho/2 (V_VC^2 - V_V^2), ejection peak"},
    {"tpg_simplified_mean", "dyn/cm^2", "mmHg", "simplified Doppler 4 V_VC^2, ejection mean"},
    {"tpg_simplified_peak", "dyn/cm^2", "mmHg", "simplified Doppler 4 V_VC^2, ejection peak"},
    // orifice areas (planar widths of the full channel)
    {"eoa_doppler", "cm", "cm^2", "EOA by continuity A_V VTI_V / VTI_VC"},
    {"eoa_gorlin_vc", "cm", "cm^2", "EOA by Gorlin with the catheter (VC) gradient"},
    {"eoa_gorlin_net", "cm", "cm^2", "EOA by Gorlin with the net gradient"},
    {"eoa_true_jet", "cm", "cm^2", "true jet area at the vena contracta (flow-weighted)"},
    // energy loss
    {"el_garcia", "dyn/cm^2", "mmHg", "Garcia energy loss with the Doppler EOA (flow-weighted)"},
    {"el_garcia_true_jet", "dyn/cm^2", "mmHg", "Garcia energy loss with the true jet area (flow-weighted)"},
    {"elco", "cm", "cm^2", "energy loss coefficient EOA A_A / (A_A - EOA), Doppler EOA"},
    {"pressure_recovery", "dyn/cm^2", "mmHg", "pressure recovery TPG_VC - TPG_net (ejection means)"},
    {"pressure_recovery_theory", "dyn/cm^2", "mmHg", "Garcia 2003 theory rho V_VC^2 r (1 - r)"},
    // jet
    {"v_vc_peak", "cm/s", "m/s", "peak jet velocity at the vena contracta"},
    {"v_v_peak", "cm/s", "m/s", "peak ventricle-section velocity"},
    {"vc_x", "cm", "", "vena contracta position (argmin of the true jet area at peak flow)"},
    // flow
    {"forward_volume", "cm^2", "", "forward volume through the valve section over the last cycle"},
    {"backward_volume", "cm^2", "", "backward volume through the valve section over the last cycle"},
    {"regurgitant_fraction", "1", "", "backward / forward volume"},
    {"ejection_flow_mean", "cm^2/s", "", "mean flow rate over ejection (full channel)"},
}};

// nullptr when the key is not a quantity.
inline const QuantityInfo* find_quantity(std::string_view key) {
  for (const auto& q : kQuantities)
    if (q.key == key) return &q;
  return nullptr;
}

}  // namespace study
