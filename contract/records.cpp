#include "contract/records.hpp"

#include <array>

namespace contract {

namespace {

constexpr std::string_view power = "erg/(s cm)";

using S = StepRecord;
const std::array<Field<S>, 35> kSeries{{
    {"step", "1", &S::step, "time step index n (t = t0 + n dt)"},
    {"t", "s", &S::t, "time"},
    {"p_in", "dyn/cm^2", &S::p_in, "imposed inlet pressure"},
    {"theta", "deg", &S::theta, "leaflet angle (90 = closed)"},
    {"omega", "rad/s", &S::omega, "leaflet angular velocity (counter-clockwise)"},
    {"tip_y", "cm", &S::tip_y, "tip ordinate"},
    {"contact", "1", &S::contact, "0 free, 1 at the opening stop, 2 at the closing stop"},
    {"Q_in", "cm^2/s", &S::Q_in, "flow rate in through the inlet"},
    {"Q_out", "cm^2/s", &S::Q_out, "flow rate out through the outlet"},
    {"Q_valve", "cm^2/s", &S::Q_valve, "flow rate through the valve section (one mesh size upstream of the hinge)"},
    {"E_k", "erg/cm", &S::E_k, "fluid kinetic energy"},
    {"E_s", "erg/cm", &S::E_s, "structure kinetic energy"},
    {"dEk_dt", power, &S::dEk_dt, "rate of the fluid kinetic energy"},
    {"dEs_dt", power, &S::dEs_dt, "rate of the structure kinetic energy"},
    {"dEh_dt", power, &S::dEh_dt, "rate of the fluid time scheme's history energy (BDF2; 0 with Euler)"},
    {"dEsh_dt", power, &S::dEsh_dt, "rate of the structure time scheme's history energy (BDF2; 0 with Euler)"},
    {"P_in", power, &S::P_in, "mechanical power in through the inlet"},
    {"P_out", power, &S::P_out, "mechanical power out through the outlet"},
    {"P_visc", power, &S::P_visc, "viscous dissipation"},
    {"P_valve", power, &S::P_valve, "power given by the fluid to the structure"},
    {"D_time", power, &S::D_time, "dissipation of the time scheme"},
    {"D_pstab", power, &S::D_pstab, "pressure-stabilisation dissipation S(p, p)"},
    {"D_pstab_cut_minus", power, &S::D_pstab_cut_minus, "part of D_pstab on the minus side (level set < 0) of the triangles cut by an enriched surface"},
    {"D_pstab_cut_plus", power, &S::D_pstab_cut_plus, "part of D_pstab on the plus side (level set >= 0) of the triangles cut by an enriched surface"},
    {"D_supg", power, &S::D_supg, "SUPG work"},
    {"D_backflow", power, &S::D_backflow, "backflow-stabilisation dissipation"},
    {"D_struct", power, &S::D_struct, "numerical dissipation of the structure scheme"},
    {"P_clamp", power, &S::P_clamp, "kinetic energy removed by the stops per unit time"},
    {"P_num", power, &S::P_num, "energy residual: what the named terms leave unexplained"},
    {"leakage", "1", &S::leakage, "D_pstab / (p_in Q_in)"},
    {"moment", "dyn", &S::moment, "fluid moment on the leaflet about the hinge"},
    {"F_x", "dyn/cm", &S::F_x, "fluid force on the leaflet, x"},
    {"F_y", "dyn/cm", &S::F_y, "fluid force on the leaflet, y"},
    {"coupling_iterations", "1", &S::coupling_iterations, "fixed-point iterations of the step"},
    {"multiplier_condition", "1", &S::multiplier_condition, "condition number of the multiplier block"},
}};

using Sec = SectionRecord;
const std::array<Field<Sec>, 8> kSections{{
    {"step", "1", &Sec::step, "time step index"},
    {"t", "s", &Sec::t, "time"},
    {"x", "cm", &Sec::x, "section abscissa"},
    {"Q", "cm^2/s", &Sec::Q, "flow rate, full channel"},
    {"p_mean", "dyn/cm^2", &Sec::p_mean, "section-mean pressure"},
    {"u_max", "cm/s", &Sec::u_max, "peak axial velocity"},
    {"a_jet", "cm", &Sec::a_jet, "true jet area (flow-weighted), full channel"},
    {"energy_flux", power, &Sec::energy_flux, "mechanical energy flux, full channel"},
}};

using A = AxisRecord;
const std::array<Field<A>, 6> kAxis{{
    {"step", "1", &A::step, "time step index"},
    {"t", "s", &A::t, "time"},
    {"x", "cm", &A::x, "abscissa on the axis"},
    {"ux", "cm/s", &A::ux, "axial velocity"},
    {"p", "dyn/cm^2", &A::p, "static pressure"},
    {"p_total", "dyn/cm^2", &A::p_total, "total pressure p + rho/2 |u|^2"},
}};

using P = ProfileRecord;
const std::array<Field<P>, 6> kProfiles{{
    {"x", "cm", &P::x, "section abscissa"},
    {"t", "s", &P::t, "time of peak valve flow"},
    {"y", "cm", &P::y, "ordinate, full channel (mirrored below the axis)"},
    {"ux", "cm/s", &P::ux, "axial velocity"},
    {"uy", "cm/s", &P::uy, "transverse velocity"},
    {"p", "dyn/cm^2", &P::p, "pressure"},
}};

using R = ReferenceRecord;
const std::array<Field<R>, 7> kReference{{
    {"t", "s", &R::t, "time"},
    {"Q", "cm^2/s", &R::Q, "flow rate in through the inlet, half channel"},
    {"P_visc", power, &R::P_visc, "viscous dissipation"},
    {"P_in", power, &R::P_in, "the inlet pressure's power p_in Q"},
    {"F_x", "dyn/cm", &R::F_x, "fluid force on the leaflet, x (reaction method)"},
    {"F_y", "dyn/cm", &R::F_y, "fluid force on the leaflet, y (reaction method)"},
    {"M", "dyn", &R::M, "fluid moment on the leaflet about the hinge (reaction method)"},
}};

}  // namespace

std::span<const Field<StepRecord>> series_fields() { return kSeries; }
std::span<const Field<SectionRecord>> section_fields() { return kSections; }
std::span<const Field<AxisRecord>> axis_fields() { return kAxis; }
std::span<const Field<ProfileRecord>> profile_fields() { return kProfiles; }
std::span<const Field<ReferenceRecord>> reference_fields() { return kReference; }

}  // namespace contract
