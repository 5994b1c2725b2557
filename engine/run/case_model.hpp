#pragma once
// The objects of one run, built from its CaseInput: the mesh, the fluid solver with the channel's
// boundary conditions, the structure and the FSI solver (the fluid alone without a structure).
// It steps them, describes each step as a StepRecord and reads/writes their checkpoint. The
// objects refer to each other, so the model is neither copied nor moved. Internal to run().
#include <filesystem>
#include <memory>
#include <optional>
#include <span>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/mesh.hpp"
#include "engine/probes/line_probe.hpp"
#include "engine/run/case_input.hpp"
#include "engine/run/checkpoint.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/run/observer.hpp"
#include "engine/run/steady_valve.hpp"
#include "engine/structure/rigid_leaflet.hpp"

namespace engine {

class CaseModel {
 public:
  // Builds the mesh and solvers; throws what they throw (InvalidInput, MeshError, ...), and
  // InvalidInput naming valve.length / valve.hinge when the leaflet does not fit the channel.
  explicit CaseModel(const CaseInput& input);
  CaseModel(const CaseModel&) = delete;
  CaseModel& operator=(const CaseModel&) = delete;

  // One time step from the current time to t_new = t + dt.
  void step(double t_new, double dt);
  // The steady solve at rest (TimeMode::steady).
  void solve_steady();
  // The record of the current state as step n at time t (steady: the state held over [0, 1]).
  StepRecord record(long n, double t);
  // The embedded surface of the current state; empty without a structure.
  std::optional<SurfaceView> surface() const;

  const Mesh& mesh() const { return mesh_; }
  const FluidSolver& fluid() const { return *fluid_; }
  bool has_structure() const { return leaflet_ != nullptr; }
  const SolverCounts& fluid_counts() const { return fluid_->solver_counts(); }

  void write_checkpoint(const std::filesystem::path& file, long step, std::span<const double> extra) const;
  // Restores the solvers (and the record's carried structure energy) from `file`.
  CheckpointContent read_checkpoint(const std::filesystem::path& file);
  // Drops every factorisation: the run that goes on after a checkpoint and the run restarted from
  // it factorise at the same steps (bit-identical restarts, docs/numerics.md).
  void request_refactorisation();

 private:
  CaseInput input_;
  Mesh mesh_;
  std::unique_ptr<FluidSolver> fluid_;
  std::unique_ptr<RigidLeaflet> leaflet_;
  std::unique_ptr<FsiSolver> fsi_;                 // transient runs with a structure
  std::optional<SteadyValveSolution> steady_;      // steady runs with a structure
  FieldProbe probe_;                               // the flow rate through the valve section
  double previous_structure_energy_ = 0;           // E_s of the last record (its rate)
  contract::PhaseSeconds phase_totals() const;     // since the start, over fluid and coupling
  contract::PhaseSeconds phase_mark_;              // phase_totals() at the last record
  contract::SolverWork work_totals() const;        // since the start, fluid block and augmented solves
  contract::SolverWork work_mark_;                 // work_totals() at the last record
  double step_seconds_ = 0;                        // wall time of the last step or solve
};

}  // namespace engine
