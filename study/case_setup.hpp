#pragma once
// From a resolved CaseConfig to the engine objects of one run: the mesh, the fluid solver with
// the channel's boundary conditions, the leaflet and the FSI solver. The model owns them all
// (they refer to each other), so it is neither copied nor moved.
#include <memory>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/mesh.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/run/time_loop.hpp"
#include "engine/structure/rigid_leaflet.hpp"
#include "study/case_config.hpp"

namespace study {

// The inlet pressure p_in(t) of the configuration [dyn/cm^2].
engine::TimeFunction inlet_pressure(const InletConfig& inlet);
// The period of the inlet (the pulse's t4; the whole run for a constant inlet) [s].
double inlet_period(const CaseConfig& config);

engine::Mesh build_mesh(const CaseConfig& config);
engine::RigidLeafletParams leaflet_params(const CaseConfig& config);
engine::FsiParams fsi_params(const CaseConfig& config);

struct CaseModel {
  explicit CaseModel(const CaseConfig& config);
  CaseModel(const CaseModel&) = delete;
  CaseModel& operator=(const CaseModel&) = delete;

  CaseConfig config;
  engine::Mesh mesh;
  engine::TimeFunction inlet;
  engine::TimeGrid grid;  // transient runs; steps = 0 for a steady solve
  std::unique_ptr<engine::FluidSolver> fluid;
  std::unique_ptr<engine::RigidLeaflet> leaflet;  // null without a valve
  std::unique_ptr<engine::FsiSolver> fsi;         // null without a valve or for a steady solve
};

}  // namespace study
