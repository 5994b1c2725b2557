#pragma once
// The paper's Test 1 (SPEC §1): straight tube [0, 6] x [0, 1], leaflet L = 0.8 hinged at (2, 1),
// J = 0.51, from θ = 90° at rest, pulse inlet, stops [θ_block, 90°].
#include <cmath>
#include <functional>
#include <vector>

#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/structure/rigid_leaflet.hpp"
#include "support/protocol_time_defaults.hpp"

namespace test_support {

struct FsiSample {
  double t, theta_deg, tip_y, moment, p_in;
  int iterations;
  double residual_ratio;  // |P_num| / P_visc of the fluid budget
  double viscous;         // P_visc [erg/(s cm)]
  double numerical;       // D_time + D_stab + D_backflow [erg/(s cm)]
  long augmented_solves;  // solves of the augmented system so far (all steps)
  long fallbacks;         // of them, the GMRES solves that failed and were solved again on fresh factors
};

struct PaperFsiOptions {
  double h = 1.0 / 16;
  double dt = 1e-3;
  double block_deg = 45.0;
  double t_end = 0.8;
  engine::CouplingScheme scheme = engine::CouplingScheme::implicit;
  engine::CouplingParams::Acceleration acceleration = engine::CouplingParams::Acceleration::aitken;
  double constant_relaxation = 0.5;
  int max_coupling_iterations = 50;
  bool sinus = false;  // the aortic-sinus wall of Test 2 (SPEC §5 defaults)
  double leaflet_refinement = 1.0;  // > 1: the Gmsh channel with cells h / this in the leaflet's sweep
  // The fluid's and the leaflet's time scheme, and the SUPG τ with or without its 2/dt: the
  // engine's defaults are the paper's (Euler, transient τ); a protocol's are BDF2 with the steady τ.
  engine::TimeScheme time_scheme = engine::TimeScheme::euler;
  bool supg_time_scale = true;
  // The augmented solve (the engine's default: monolithic) and the geometry-explicit step's joint
  // solve for ω (FsiParams::joint_velocity_solve).
  engine::AugmentedSolve augmented_solve = engine::AugmentedSolve::monolithic;
  bool joint_velocity_solve = true;
  engine::PressureStabilisationForm pressure_stabilisation_form = engine::PressureStabilisationForm::full;
  // Set: the leaflet moves as θ(t) [deg] says (valve.mode prescribed), whatever its load.
  std::function<double(double t)> prescribed_theta_deg;
};

// A protocol's time defaults (today BDF2 with the steady τ) on these options.
inline PaperFsiOptions with_protocol_time_defaults(PaperFsiOptions o) {
  const ProtocolTimeDefaults d = protocol_time_defaults();
  o.time_scheme = d.scheme;
  o.supg_time_scale = d.supg_time_scale;
  return o;
}

inline std::vector<FsiSample> run_paper_fsi(const PaperFsiOptions& o) {
  using namespace engine;
  ChannelMeshParams mp;
  mp.h = o.h;
  if (o.sinus) mp.wall_profile = sinus_wall();
  if (o.leaflet_refinement > 1.0)
    mp.leaflet_region = LeafletRegion{.hinge = Point(2.0, 1.0), .length = 0.8, .refinement = o.leaflet_refinement};
  const Mesh mesh = make_half_channel(mp);
  ChannelBoundaryOptions bc;
  const PaperPulse pulse;
  bc.inlet_pressure = pulse;
  FluidParams fluid_params;
  fluid_params.time_scheme = o.time_scheme;
  fluid_params.supg_time_scale = o.supg_time_scale;
  fluid_params.pressure_stabilisation_form = o.pressure_stabilisation_form;
  FluidSolver fluid(mesh, fluid_params, channel_boundaries(bc));
  RigidLeafletParams lp;
  lp.block_deg = o.block_deg;
  lp.time_scheme = o.time_scheme;
  if (o.prescribed_theta_deg) {
    lp.mode = MotionMode::prescribed;
    lp.prescribed_theta_deg = o.prescribed_theta_deg;
  }
  RigidLeaflet leaflet(lp);
  FsiParams fp;
  fp.scheme = o.scheme;
  fp.coupling.acceleration = o.acceleration;
  fp.coupling.constant_relaxation = o.constant_relaxation;
  fp.coupling.max_iterations = o.max_coupling_iterations;
  fp.augmented_solve = o.augmented_solve;
  fp.joint_velocity_solve = o.joint_velocity_solve;
  FsiSolver fsi(fluid, leaflet, fp);
  std::vector<FsiSample> samples;
  const long steps = std::lround(o.t_end / o.dt);
  for (long n = 1; n <= steps; ++n) {
    const double t = n * o.dt;
    const auto& r = fsi.step(t, o.dt);
    const auto& e = fluid.energy();
    samples.push_back({t, RigidLeaflet::theta_deg(leaflet.state()), leaflet.tip(leaflet.state()).y(), r.load.moment,
                       pulse(t), r.coupling_iterations, std::abs(e.residual()) / e.viscous_dissipation,
                       e.viscous_dissipation, e.numerical_dissipation(), fsi.linear_solver_counts().krylov_solves + fsi.linear_solver_counts().direct_solves,
                       fsi.linear_solver_counts().krylov_fallbacks});
  }
  return samples;
}

}  // namespace test_support
