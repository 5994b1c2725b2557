#pragma once
// The study on a cluster (issue "where the indices fail" §7): `mpirun -n N study PROTOCOL` (or
// `srun -n N study PROTOCOL`) runs the cases on ranks 1..N-1, handed out one at a time by rank 0
// as each rank finishes (dynamic: long and short cases mix), into the same case folders with the
// same skip/resume rules, summary, report and exit codes as the local workers. Rank 0 schedules
// and reports; it waits with a sleeping probe, not a busy one, so it costs no core. Built when
// CMake finds MPI (AVS_HAVE_MPI); without it, or with one rank, the local workers run.
#include <filesystem>

#include "study/protocol.hpp"
#include "study/study_run.hpp"

namespace study {

// True when this process was started by an MPI launcher (mpirun, mpiexec, srun) and the study
// was built with MPI.
bool launched_by_mpi();

// MPI_Init / MPI_Finalize around the whole program (every rank calls both).
void mpi_begin(int* argc, char*** argv);
void mpi_end();
int mpi_rank();
int mpi_size();
// Ends every rank with this exit code (an interrupted or failed driver).
[[noreturn]] void mpi_abort(int code);

// Every rank calls it; rank 0 returns the study's exit code, the others 0.
int run_study_mpi(const Protocol& protocol, const std::filesystem::path& protocol_file, const StudyOptions& options);

}  // namespace study
