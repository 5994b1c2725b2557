#pragma once
// Checkpoint / restart of a run (docs/results.md "checkpoint.bin", docs/numerics.md "Restart"):
// one binary file holding everything the next step reads — the fluid state u^n, p^n, its time
// and step count, the structure's committed state and history, the coupling's carry-over — and
// the caller's own accumulators ("extra"), doubles stored bit for bit. A run restarted from the
// checkpoint of step k reproduces the uninterrupted run bit for bit, provided the uninterrupted
// run called request_refactorisation() right after writing it (engine::run does): the LU factors
// are not saved, so both runs factorise afresh at step k + 1.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "engine/common/errors.hpp"
#include "engine/fluid/fluid_solver.hpp"
#include "engine/run/fsi_solver.hpp"

namespace engine {

// A checkpoint file cannot be read or does not belong to this run; the message names the file.
class CheckpointError : public Error {
 public:
  using Error::Error;
};

struct CheckpointContent {
  long step = 0;               // the step after which the checkpoint was written
  std::vector<double> extra;   // the caller's values, as given to write_checkpoint
};

// Writes the checkpoint of `fsi` (its fluid, structure and coupling) after step `step`, atomically
// (write_file_atomically: `file` holds the previous or the new checkpoint, never a torn one).
// Throws contract::Error naming the file if writing fails.
void write_checkpoint(const std::filesystem::path& file, const FsiSolver& fsi, long step,
                      std::span<const double> extra = {});
// The same for a fluid-only run.
void write_checkpoint(const std::filesystem::path& file, const FluidSolver& fluid, long step,
                      std::span<const double> extra = {});

// Restores `fsi` (and its fluid and structure) from `file`; construct the objects exactly as for
// a fresh run first. Returns the step and the extra values. Throws CheckpointError naming the
// file for a missing or unreadable file, a wrong magic, format version or kind (fluid-only vs
// valve), a checksum mismatch (corrupted or truncated), inconsistent sizes, a checkpoint of
// another mesh (vertex count) or another structure (parameters, multiplier points).
CheckpointContent read_checkpoint(const std::filesystem::path& file, FsiSolver& fsi);
CheckpointContent read_checkpoint(const std::filesystem::path& file, FluidSolver& fluid);

}  // namespace engine
