#pragma once
// One fully resolved study case: every parameter has a value (the protocol's `base`, overridden
// by the case and the sweep, defaults filled in). Plain data in the protocol's units (CGS, s,
// degrees); docs/protocols.md documents every key. `study/case_setup` maps it onto engine objects.
#include <optional>
#include <string>
#include <vector>

namespace study {

struct GeometryConfig {
  double length = 6.0;   // channel length [cm] (inlet x = 0, outlet x = length)
  double height = 1.0;   // half-channel height [cm] (axis y = 0, wall y = height)
  bool sinus = false;    // the aortic-sinus bulge of Test 2 (SPEC §5)
  double sinus_start = 2.0, sinus_length = 1.6, sinus_amplitude = 0.35;  // x_s, l_s, a [cm]
  bool operator==(const GeometryConfig&) const = default;
};

struct MeshConfig {
  double h = 1.0 / 32.0;  // nominal cell size [cm]
  // Optional graded refinement in x: cells of h / refinement on [begin, end] (0 = none).
  double refine_begin = 0.0, refine_end = 0.0, refinement = 1.0;
  bool operator==(const MeshConfig&) const = default;
};

struct FluidConfig {
  double rho = 1.0;      // [g/cm^3]
  double eta = 0.03;     // [P]
  bool convection = true;
  bool supg = true;
  double pressure_stabilisation = 0.01;  // Brezzi–Pitkäranta alpha [1]
  int refactorisation_interval = 10;     // fluid-only runs: LU every k steps (1 = every step)
  bool operator==(const FluidConfig&) const = default;
};

enum class InletKind { paper_pulse, constant };

struct InletConfig {
  InletKind kind = InletKind::paper_pulse;
  double p0 = 500.0;                          // pulse amplitude [dyn/cm^2]
  double t1 = 0.3, t2 = 0.4, t3 = 0.7, t4 = 0.8;  // pulse phases [s]; t4 is the period
  double pressure = 500.0;                    // constant inlet pressure [dyn/cm^2] (kind constant)
  double outlet_pressure = 0.0;               // [dyn/cm^2]
  bool operator==(const InletConfig&) const = default;
};

enum class ValveMode { none, free, fixed, prescribed };

struct ValveConfig {
  ValveMode mode = ValveMode::free;  // none: the tube without valve
  double hinge_x = 2.0, hinge_y = 1.0;  // C [cm], on the wall
  double length = 0.8;       // L [cm]
  double inertia = 0.51;     // J [g cm^2 / cm]
  double block_deg = 45.0;   // opening stop θ_block [deg], in (0, 90)
  double max_deg = 90.0;     // closing stop [deg]
  double theta0_deg = 90.0;  // initial angle [deg]
  double fixed_deg = 90.0;   // angle of a fixed leaflet [deg]
  // prescribed: θ(t) piecewise linear through (times[i], angles[i]), periodic with the last time.
  std::vector<double> prescribed_times, prescribed_deg;
  bool operator==(const ValveConfig&) const = default;
};

enum class CouplingSchemeKind { implicit, geometry_explicit };
enum class AccelerationKind { aitken, constant };

struct CouplingConfig {
  CouplingSchemeKind scheme = CouplingSchemeKind::implicit;
  AccelerationKind acceleration = AccelerationKind::aitken;
  double relaxation = 0.5;     // initial (Aitken) or fixed (constant) relaxation
  double tolerance = 1e-6;     // relative fixed-point tolerance on ω [1]
  double absolute_tolerance = 1e-8;  // absolute tolerance on ω [rad/s]
  int max_iterations = 50;
  bool operator==(const CouplingConfig&) const = default;
};

enum class TimeMode { transient, steady };

struct TimeConfig {
  TimeMode mode = TimeMode::transient;  // steady: one Stokes solve (convection off, fixed/no valve)
  double dt = 1e-3;   // [s]
  int cycles = 5;     // simulated periods of the inlet pulse (t_end = cycles * t4)
  double t_end = 0.0; // [s] derived = cycles * t4 (for a constant inlet: given)
  bool operator==(const TimeConfig&) const = default;
};

struct SectionsConfig {
  double ventricle_x = 1.0;  // V [cm] (SPEC §4 default C_x - 1)
  double aorta_x = 5.0;      // A [cm], after the pressure recovery
  std::optional<double> doppler_x;  // Doppler sample volume; empty: at the vena contracta
  double spacing = 0.05;     // spacing of the vena-contracta candidate sections [cm]
  int samples = 0;           // points per section profile; 0: 4 per cell (4 / h + 1)
  bool operator==(const SectionsConfig&) const = default;
};

struct OutputConfig {
  std::vector<double> snapshot_times;  // [s]; fields + leaflet written at the nearest steps
  long checkpoint_every = 200;         // steps between checkpoints (0: none)
  bool operator==(const OutputConfig&) const = default;
};

struct LimitsConfig {
  double wall_time_s = 3600.0;  // a case running longer fails with this reason
  bool operator==(const LimitsConfig&) const = default;
};

struct CaseConfig {
  GeometryConfig geometry;
  MeshConfig mesh;
  FluidConfig fluid;
  InletConfig inlet;
  ValveConfig valve;
  CouplingConfig coupling;
  TimeConfig time;
  SectionsConfig sections;
  OutputConfig output;
  LimitsConfig limits;
  bool operator==(const CaseConfig&) const = default;
};

}  // namespace study
