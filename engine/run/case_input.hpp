#pragma once
// Everything one run needs, as plain aggregates in engine units (CGS, s, degrees): the channel
// and its mesh, the fluid and its linear solver, the boundary data, the structure (or none: a
// channel without valve), the coupling, the time grid and what to write. The study fills one of
// these per case (study/to_engine.cpp); engine::run (run.hpp) turns it into a run.
#include <filesystem>
#include <optional>
#include <vector>

#include "engine/fluid/fluid_params.hpp"
#include "engine/fluid/ejection_pulse.hpp"
#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/run/time_loop.hpp"
#include "engine/structure/rigid_leaflet.hpp"

namespace engine {

enum class TimeMode {
  transient,  // steps n = 1..grid.steps, t_n = grid.t0 + n dt
  steady,     // one steady solve at rest (Stokes past a fixed structure, or the channel alone),
              // reported as its state held over [0, 1] s: records at steps 0 and 1
};

struct TimeInput {
  TimeMode mode = TimeMode::transient;
  TimeGrid grid;  // transient runs
};

// Files the run writes itself, in `folder` (docs/results.md); an empty folder writes nothing.
struct OutputRequest {
  std::filesystem::path folder;
  std::vector<double> snapshot_times;  // fields (+ surface) at the nearest steps [s]
  long checkpoint_every = 0;           // steps between checkpoints (checkpoint.bin); 0: none
};

struct CaseInput {
  ChannelMeshParams mesh;              // the half channel (geometry and cell sizes)
  FluidParams fluid;                   // including the linear solver
  ChannelBoundaryOptions boundaries;   // inlet pressure, outlet, their stabilisation
  std::optional<RigidLeafletParams> structure;  // none: the channel without valve
  FsiParams coupling;                  // moment_centre is taken from the structure's hinge
  TimeInput time;
  OutputRequest output;
};

// Throws InvalidInput naming the parameter for any value the run would refuse, without building
// a mesh or a solver (the cheap checks of every component; a leaflet that leaves the channel is
// found when the mesh exists, at the start of run()).
void validate(const CaseInput& input);

// The abscissa of the valve section (the valve flow rate Q_valve): one nominal mesh size h upstream
// of the hinge, off the leaflet at every angle — the section x = hinge_x runs along a closed (90°)
// leaflet, where the discrete velocity flux misses the flow (docs/validation.md).
inline double valve_section_x(double hinge_x, double h) { return hinge_x - h; }

}  // namespace engine
