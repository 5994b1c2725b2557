#pragma once
// One fully resolved study case: every parameter has a value (the protocol's `base`, overridden
// by the case and the sweep, defaults filled in, derived values computed). Plain data in the
// protocol's units (CGS, s, degrees), one member per protocol key. The schema table
// (study/schema.cpp) gives each key's path, type, default, range, unit and meaning — the
// defaults live there, not here (default_config()); study/to_engine.cpp maps a case onto the
// engine's CaseInput.
#include <optional>
#include <string>
#include <vector>

namespace study {

struct GeometryConfig {
  double length{}, height{};  // channel length, half-channel height [cm]
  bool sinus{};               // the aortic-sinus bulge of Test 2 (SPEC §5)
  double sinus_start{}, sinus_length{}, sinus_amplitude{};  // x_s, l_s [cm], a [1]
  // The aorta's size: the half height downstream, reached from `height` by a smooth (cosine)
  // change over [aorta_start, aorta_start + aorta_transition].
  double aorta_height{}, aorta_start{}, aorta_transition{};
  bool operator==(const GeometryConfig&) const = default;
};

struct MeshConfig {
  double h{};                                     // nominal cell size [cm]
  double refine_begin{}, refine_end{}, refinement{};  // cells of h / refinement on [begin, end]
  double refine_y_end{};  // > 0: the rows up to this fraction of the local height refined too
  // > 1: a Gmsh mesh with cells of h / leaflet_refinement in the leaflet's sweep widened by
  // leaflet_margin [cm] (engine::LeafletRegion).
  double leaflet_refinement{}, leaflet_margin{};
  bool operator==(const MeshConfig&) const = default;
};

// The SUPG parameter τ: with the time scale 2/dt (the usual transient τ) or without it.
enum class SupgTauKind { transient, steady };

// What the pressure stabilisation penalises: grad p (full, Brezzi–Pitkäranta) or grad p minus its
// lagged projection (projected; engine::PressureStabilisationForm).
enum class PressureStabilisationKind { full, projected };

struct FluidConfig {
  double rho{}, eta{};  // [g/cm^3], [P]
  bool convection{}, supg{};
  SupgTauKind supg_tau{};
  double pressure_stabilisation{};  // Brezzi–Pitkäranta alpha [1]
  PressureStabilisationKind pressure_stabilisation_form{};
  int refactorisation_interval{};   // LU every k steps (1 = every step)
  int refactorise_above_iterations{};  // 0: the schedule; n: LU when GMRES needs more than n per solve
  double refactorisation_cost{};       // 0: the schedule; F: the augmented LU by cost, F GMRES iterations' worth
  bool operator==(const FluidConfig&) const = default;
};

// paper_pulse: the pressure of SPEC §1; constant: a constant pressure; ejection_flow: a prescribed
// flow rate (engine/fluid/ejection_pulse.hpp), the cases then compared at equal flow.
enum class InletKind { paper_pulse, constant, ejection_flow };

// Periodic inlets (period t4): the pulse and the ejection flow.
inline bool periodic(InletKind kind) { return kind != InletKind::constant; }

struct InletConfig {
  InletKind kind{};
  double p0{};                   // pulse amplitude [dyn/cm^2]
  double t1{}, t2{}, t3{}, t4{}; // pulse phases [s]; t4 is the period
  double pressure{};             // constant inlet pressure [dyn/cm^2]
  double stroke_volume{}, ejection_time{};  // ejection_flow: forward volume [cm^2, full channel], its time [s]
  double closing_volume{}, closing_time{};  // ejection_flow: the closing backflow's volume and time
  double outlet_pressure{};      // [dyn/cm^2]
  bool operator==(const InletConfig&) const = default;
};

enum class ValveMode { none, free, fixed, prescribed };

struct ValveConfig {
  ValveMode mode{};                // none: the tube without valve
  double hinge_x{}, hinge_y{};     // C [cm], on the wall
  double length{};                 // L [cm]
  double inertia{};                // J [g cm^2 / cm]
  double block_deg{}, max_deg{};   // the stops [deg]
  double theta0_deg{};             // initial angle [deg]
  double fixed_deg{};              // angle of a fixed leaflet [deg]
  // prescribed: θ(t) piecewise linear through (times[i], angles[i]), periodic with the last time.
  std::vector<double> prescribed_times, prescribed_deg;
  bool operator==(const ValveConfig&) const = default;
};

enum class CouplingSchemeKind { implicit, geometry_explicit };
enum class AccelerationKind { aitken, constant };
enum class AugmentedSolveKind { bordered, monolithic, adaptive };

struct CouplingConfig {
  CouplingSchemeKind scheme{};
  AccelerationKind acceleration{};
  AugmentedSolveKind augmented_solve{};  // the linear algebra of the (u, p, e, λ) system
  double relaxation{};          // initial (Aitken) or fixed (constant) relaxation
  double tolerance{};           // relative fixed-point tolerance on ω [1]
  double absolute_tolerance{};  // [rad/s]
  int max_iterations{};
  bool operator==(const CouplingConfig&) const = default;
};

// The pressure across the embedded leaflet (docs/numerics.md "Pressure enrichment").
enum class PressureJumpKind { none, heaviside };
enum class TipRuleKind { extended, tip_element, crack };

struct SurfaceConfig {
  PressureJumpKind pressure_jump{};  // heaviside: enriched pressure; none: the paper's continuous P1
  TipRuleKind tip_rule{};            // the enrichment at the free tip
  double spacing_factor{};           // multiplier points about this many local cell sizes apart
  bool operator==(const SurfaceConfig&) const = default;
};

enum class TimeMode { transient, steady };

enum class TimeIntegratorKind { euler, bdf2 };

struct TimeConfig {
  TimeMode mode{};
  TimeIntegratorKind integrator{};  // the time derivative of the fluid and the leaflet
  double dt{};     // [s]
  int cycles{};    // simulated periods of the inlet pulse (the most, with a periodicity stop)
  double t_end{};  // [s]: derived (cycles t4) for a pulse, given for a constant inlet
  double periodicity{};  // stop when two consecutive cycles' indices agree this closely (0: off)
  int min_cycles{};      // cycles run before the periodicity is checked
  int average_cycles{};  // the indices are the mean of the last this many cycles' (1: the last's)
  bool operator==(const TimeConfig&) const = default;
};

// Where the vena-contracta quantities are read: one section, held (a Doppler sample volume and a
// catheter tip), or at every step the extremum over the candidate sections (a continuous-wave
// Doppler's envelope along its beam, a catheter's pull-back minimum, the narrowest jet).
enum class VenaContractaKind { peak_flow_section, envelope };

struct SectionsConfig {
  double ventricle_x{}, aorta_x{};  // V, A [cm]
  std::optional<double> doppler_x;  // Doppler sample volume; empty: at the vena contracta
  VenaContractaKind vena_contracta{};
  double vena_contracta_tolerance{};  // jet areas this close to the least are minima alike (relative)
  double spacing{};                 // spacing of the vena-contracta candidates [cm]
  int samples{};                    // points per section profile; 0: automatic
  bool operator==(const SectionsConfig&) const = default;
};

struct OutputConfig {
  std::vector<double> snapshot_times;  // [s]
  long checkpoint_every{};             // steps between checkpoints (0: none)
  bool operator==(const OutputConfig&) const = default;
};

struct LimitsConfig {
  double wall_time_s{};  // a case running longer fails with this reason
  int memory_mb{};       // address-space limit of the case's worker process (0: none)
  bool operator==(const LimitsConfig&) const = default;
};

// Error bars (issue "where the indices fail" §4): companion runs of the case on meshes
// mesh_ratio and mesh_ratio^2 times coarser. With one (levels 2) each index gets the
// grid-convergence index u = safety_factor |f_coarse - f| / (mesh_ratio^order - 1) (Roache 1994);
// with two (levels 3) the observed order, Richardson's value and Roy's error bar
// (study/grid_convergence.hpp). They change the summary, never the case's run.
struct UncertaintyConfig {
  double mesh_ratio{};     // 1: no companion, no error bar
  double order{};          // assumed (levels 2) or formal (levels 3) order of convergence
  double safety_factor{};  // 3 for two grids
  int levels{};            // meshes of the ladder, the case's included: 2 or 3
  bool operator==(const UncertaintyConfig&) const = default;
};

// The body-fitted reference (engine/bodyfitted/): a fixed-leaflet case (steady, or transient under
// the paper's pulse) solved also on a slit mesh with P2/P1, the gaps written to reference.json
// (docs/results.md).
struct ReferenceConfig {
  bool body_fitted{};
  double h{};  // body-fitted size along the leaflet [cm] (2h far away, graded to the tip)
  bool operator==(const ReferenceConfig&) const = default;
};

struct CaseConfig {
  GeometryConfig geometry;
  MeshConfig mesh;
  FluidConfig fluid;
  InletConfig inlet;
  ValveConfig valve;
  CouplingConfig coupling;
  SurfaceConfig surface;
  TimeConfig time;
  SectionsConfig sections;
  OutputConfig output;
  LimitsConfig limits;
  UncertaintyConfig uncertainty;
  ReferenceConfig reference;
  bool operator==(const CaseConfig&) const = default;
};

// Every key at its schema default (derived keys get their values when a protocol is resolved).
CaseConfig default_config();

}  // namespace study
