#pragma once
// The records the result files hold, one struct per file row (docs/results.md):
//   StepRecord     series.csv    one per time step of a run (the engine emits it every step)
//   SectionRecord  sections.csv  one per section and recorded step (the study's sections)
//   AxisRecord     axis.csv      one per axis point at the snapshot steps
//   ProfileRecord  profiles.csv  one per profile point (V, VC, A at peak valve flow)
//   ReferenceRecord reference_series.csv  one per step of a transient body-fitted reference
// and their column tables. Units are the engine's CGS (cm, g, s), per unit depth where 2D.
#include <limits>
#include <span>

#include "contract/csv.hpp"
#include "contract/record_fields.hpp"

namespace contract {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// Wall time of one step by phase [s]; measured, so never part of a file that must reproduce.
struct PhaseSeconds {
  double assembly = 0;       // matrices and right-hand sides
  double factorisation = 0;  // LU factorisations
  double solve = 0;          // direct and Krylov solves
  double placement = 0;      // the embedded surface: points, interpolation, enrichment
  double coupling = 0;       // the whole coupled step (fluid + structure + coupling iterations)
};

// What the linear solvers did in one step, over the fluid block and (with a structure) the
// augmented system: counts, not written to series.csv either (status.json sums them).
struct SolverWork {
  long factorisations = 0;     // LU factorisations (fluid block or augmented matrix), fallbacks included
  long direct_solves = 0;      // solves by a fresh LU (the monolithic solve right after it factorised)
  long krylov_solves = 0;      // GMRES solves
  long krylov_iterations = 0;  // their iterations
  long krylov_fallbacks = 0;   // GMRES failed on the stale factors: refactorised and solved again
  long column_solves = 0;      // bordered solve: sparse triangular solves for its Schur complement
  long monolithic_prepares = 0;  // adaptive solve: augmented systems solved monolithic (the surface at rest)
};

// Field by field: totals over steps, and a step as the difference of two totals.
inline PhaseSeconds& operator+=(PhaseSeconds& a, const PhaseSeconds& b) {
  a.assembly += b.assembly;
  a.factorisation += b.factorisation;
  a.solve += b.solve;
  a.placement += b.placement;
  a.coupling += b.coupling;
  return a;
}
inline PhaseSeconds operator-(PhaseSeconds a, const PhaseSeconds& b) {
  a.assembly -= b.assembly;
  a.factorisation -= b.factorisation;
  a.solve -= b.solve;
  a.placement -= b.placement;
  a.coupling -= b.coupling;
  return a;
}
inline SolverWork& operator+=(SolverWork& a, const SolverWork& b) {
  a.factorisations += b.factorisations;
  a.direct_solves += b.direct_solves;
  a.krylov_solves += b.krylov_solves;
  a.krylov_iterations += b.krylov_iterations;
  a.krylov_fallbacks += b.krylov_fallbacks;
  a.column_solves += b.column_solves;
  a.monolithic_prepares += b.monolithic_prepares;
  return a;
}
inline SolverWork operator-(SolverWork a, const SolverWork& b) {
  a.factorisations -= b.factorisations;
  a.direct_solves -= b.direct_solves;
  a.krylov_solves -= b.krylov_solves;
  a.krylov_iterations -= b.krylov_iterations;
  a.krylov_fallbacks -= b.krylov_fallbacks;
  a.column_solves -= b.column_solves;
  a.monolithic_prepares -= b.monolithic_prepares;
  return a;
}

// What one time step did. Structure fields are NaN (and contact 0) without a structure.
struct StepRecord {
  long step = 0;
  double t = 0;                        // [s]
  double p_in = 0;                     // inlet pressure [dyn/cm^2]
  double theta = kNoValue;             // leaflet angle, 90 = closed [deg]
  double omega = kNoValue;             // leaflet angular velocity, counter-clockwise [rad/s]
  double tip_y = kNoValue;             // tip ordinate [cm]
  int contact = 0;                     // 0 free, 1 at the opening stop, 2 at the closing stop
  double Q_in = 0, Q_out = 0;          // flow rates in through the inlet, out through the outlet [cm^2/s]
  double Q_valve = kNoValue;           // flow rate through the section one mesh size upstream of the hinge [cm^2/s]
  double E_k = 0, E_s = 0;             // kinetic energy of fluid and structure [erg/cm]
  double dEk_dt = 0, dEs_dt = 0;       // their rates [erg/(s cm)]
  double dEh_dt = 0;                   // rate of the fluid time scheme's history energy (BDF2)
  double dEsh_dt = 0;                  // rate of the structure time scheme's history energy (BDF2)
  double P_in = 0, P_out = 0;          // mechanical power in through the inlet, out through the outlet
  double P_visc = 0;                   // viscous dissipation
  double P_valve = 0;                  // power given by the fluid to the structure
  double D_time = 0, D_pstab = 0, D_supg = 0, D_backflow = 0;  // numerical dissipation by source
  double D_pstab_cut_minus = 0, D_pstab_cut_plus = 0;  // the part of D_pstab on each side of the cut triangles
  double D_struct = 0;                 // the structure scheme's numerical dissipation
  double P_clamp = 0;                  // kinetic energy removed by the stops, per unit time
  double P_num = 0;                    // what the named terms leave unexplained (zero to solver precision)
  double leakage = 0;                  // D_pstab / (p_in Q_in)
  double moment = 0;                   // fluid moment on the leaflet about the hinge [dyn]
  double F_x = 0, F_y = 0;             // fluid force on the leaflet [dyn/cm]
  int coupling_iterations = 0;
  double multiplier_condition = 0;     // cond(K K^T) of the multiplier block
  PhaseSeconds seconds;                // not written to series.csv
  SolverWork work;                     // nor this
};

struct SectionRecord {
  long step = 0;
  double t = 0, x = 0;
  double Q = 0, p_mean = 0, u_max = 0, a_jet = 0, energy_flux = 0;
};

struct AxisRecord {
  long step = 0;
  double t = 0, x = 0, ux = 0, p = 0, p_total = 0;
};

struct ProfileRecord {
  double x = 0, t = 0, y = 0, ux = 0, uy = 0, p = 0;
};

struct ReferenceRecord {
  double t = 0, Q = 0, P_visc = 0, P_in = 0, F_x = 0, F_y = 0, M = 0;
};

std::span<const Field<StepRecord>> series_fields();
std::span<const Field<SectionRecord>> section_fields();
std::span<const Field<AxisRecord>> axis_fields();
std::span<const Field<ProfileRecord>> profile_fields();
std::span<const Field<ReferenceRecord>> reference_fields();

// The field table of each record type, for generic code.
template <class Record> std::span<const Field<Record>> fields_of();
template <> inline std::span<const Field<StepRecord>> fields_of<StepRecord>() { return series_fields(); }
template <> inline std::span<const Field<SectionRecord>> fields_of<SectionRecord>() { return section_fields(); }
template <> inline std::span<const Field<AxisRecord>> fields_of<AxisRecord>() { return axis_fields(); }
template <> inline std::span<const Field<ProfileRecord>> fields_of<ProfileRecord>() { return profile_fields(); }
template <> inline std::span<const Field<ReferenceRecord>> fields_of<ReferenceRecord>() { return reference_fields(); }

// The column name of a record member: column_of(&StepRecord::P_visc) == "P_visc".
template <class Record, class T>
std::string_view column_of(T Record::*member) {
  return column_name(fields_of<Record>(), member);
}

// The column of a file read back, by record member: column(series, &StepRecord::t).
template <class Record, class T>
const std::vector<double>& column(const CsvTable& table, T Record::*member) {
  return table.column(column_of(member));
}

// The file's columns and one row of a record, in the table's order.
template <class Record>
std::vector<CsvColumn> columns_of() {
  return csv_columns(fields_of<Record>());
}
template <class Record>
std::vector<double> row_of(const Record& record) {
  return csv_row(fields_of<Record>(), record);
}

}  // namespace contract
