#pragma once
// The per-case quantity keys of docs/results.md (indices.json "quantities", summary.json/csv), in
// report order, with their units and a short label. The one list: the study writes these keys,
// the protocol's checks name them and the reports read them. Units in the files take precedence.
#include <array>
#include <string_view>

namespace contract {

struct QuantityInfo {
  std::string_view key;
  std::string_view unit;      // simulation (CGS) unit of "value"
  std::string_view clinical;  // clinical unit of "clinical" ("" when none)
  std::string_view label;     // short human label
  std::string_view group;     // table section
};

inline constexpr std::array<QuantityInfo, 28> kQuantities{{
    {"el_true", "dyn/cm^2", "mmHg", "true energy loss (energy flux V → A per ejected volume)", "truth"},
    {"dissipation_cycle", "erg/cm", "", "viscous dissipation over the last cycle, whole domain", "truth"},
    {"dissipation_with_stabilisation_cycle", "erg/cm", "",
     "viscous plus the stabilisations' dissipation (pressure, SUPG), last cycle, whole domain", "truth"},
    {"tpg_catheter_mean", "dyn/cm^2", "mmHg", "catheter TPG p_V − p_VC, ejection mean", "pressure gradients"},
    {"tpg_catheter_peak", "dyn/cm^2", "mmHg", "catheter TPG p_V − p_VC, ejection peak", "pressure gradients"},
    {"tpg_net_mean", "dyn/cm^2", "mmHg", "net TPG p_V − p_A, ejection mean", "pressure gradients"},
    {"tpg_net_peak", "dyn/cm^2", "mmHg", "net TPG p_V − p_A, ejection peak", "pressure gradients"},
    {"tpg_doppler_mean", "dyn/cm^2", "mmHg", "Doppler TPG ρ/2 (V_VC² − V_V²), ejection mean", "pressure gradients"},
    {"tpg_doppler_peak", "dyn/cm^2", "mmHg", "Doppler TPG ρ/2 (V_VC² − V_V²), ejection peak", "pressure gradients"},
    {"tpg_simplified_mean", "dyn/cm^2", "mmHg", "simplified Doppler 4 V_VC², ejection mean", "pressure gradients"},
    {"tpg_simplified_peak", "dyn/cm^2", "mmHg", "simplified Doppler 4 V_VC², ejection peak", "pressure gradients"},
    {"eoa_doppler", "cm", "cm^2", "EOA by continuity A_V VTI_V / VTI_VC", "orifice areas"},
    {"eoa_gorlin_vc", "cm", "cm^2", "EOA by Gorlin, catheter (VC) gradient", "orifice areas"},
    {"eoa_gorlin_net", "cm", "cm^2", "EOA by Gorlin, net gradient", "orifice areas"},
    {"eoa_true_jet", "cm", "cm^2", "true jet area at the vena contracta", "orifice areas"},
    {"el_garcia", "dyn/cm^2", "mmHg", "Garcia energy loss, Doppler EOA", "energy loss"},
    {"el_garcia_true_jet", "dyn/cm^2", "mmHg", "Garcia energy loss, true jet area", "energy loss"},
    {"elco", "cm", "cm^2", "energy loss coefficient EOA A_A / (A_A − EOA)", "energy loss"},
    {"pressure_recovery", "dyn/cm^2", "mmHg", "pressure recovery TPG_VC − TPG_net", "energy loss"},
    {"pressure_recovery_theory", "dyn/cm^2", "mmHg", "Garcia 2003 theory ρ V_VC² r (1 − r)", "energy loss"},
    {"v_vc_peak", "cm/s", "m/s", "peak jet velocity at the vena contracta", "jet"},
    {"v_v_peak", "cm/s", "m/s", "peak ventricle-section velocity", "jet"},
    {"dvi", "1", "", "Doppler velocity index V_V / V_VC (ejection peaks)", "jet"},
    {"vc_x", "cm", "", "vena contracta position", "jet"},
    {"forward_volume", "cm^2", "", "forward volume through the valve, last cycle", "flow"},
    {"backward_volume", "cm^2", "", "backward volume through the valve, last cycle", "flow"},
    {"regurgitant_fraction", "1", "", "backward / forward volume", "flow"},
    {"ejection_flow_mean", "cm^2/s", "", "mean flow rate over ejection (full channel)", "flow"},
}};

inline const QuantityInfo* find_quantity(std::string_view key) {
  for (const auto& q : kQuantities)
    if (q.key == key) return &q;
  return nullptr;
}

}  // namespace contract
