#pragma once
// The engine's entry point: one case from its CaseInput to the end of its time grid (or its
// steady state), every step reported to the observers as a StepRecord. The run writes the files
// its OutputRequest asks for (series.csv, the snapshots and fields.pvd, checkpoint.bin) through
// observers of its own, placed before the caller's (checkpoints after them, so that a
// checkpoint holds every observer's state as of its step).
#include <filesystem>
#include <optional>
#include <vector>

#include "engine/run/case_input.hpp"
#include "engine/run/observer.hpp"

namespace engine {

struct RunSummary {
  long first_step = 1;   // 1, or k + 1 after a restart from the checkpoint of step k
  long last_step = 0;    // the last step reported (before the grid's end when an observer finished it)
  long checkpoints = 0;  // checkpoints written by this run
  SolverCounts linear_solver;  // of the fluid block (a structure adds its augmented solves)
};

// resume_from: the checkpoint of an interrupted run of the same input and observers; the run
// continues after its step and its files end byte-identical to an uninterrupted run's. Throws
// InvalidInput (bad input), MeshError, EmbeddedSurfaceError, CouplingError, Divergence,
// CheckpointError (a checkpoint of another run) and what the observers throw.
RunSummary run(const CaseInput& input, const std::vector<Observer*>& observers,
               const std::optional<std::filesystem::path>& resume_from = std::nullopt);

}  // namespace engine
