#pragma once
// Runs the cases of a protocol concurrently, one worker process per core (each single-threaded):
// a case that crashes, hangs past its wall-time limit or diverges fails alone while the others
// finish. Complete cases of the same configuration are skipped, interrupted ones resume from
// their checkpoints. Then the summary, the ranking guard and the report.
#include <filesystem>

#include "study/protocol.hpp"

namespace study {

struct StudyOptions {
  std::filesystem::path output;   // the study folder
  int jobs = 1;                   // concurrent cases
  bool quiet = false;             // no progress display
  bool report = true;             // write the HTML report at the end
};

// SIGINT and SIGTERM set a flag instead of ending the driver: running cases are stopped, queued
// ones are not started, and run_study returns 130. main() installs it first, so that a signal
// while the protocol is read also ends in 130; run_study installs it too.
void install_interrupt_handlers();

// Exit codes (docs/protocols.md): 0 all complete and every ranking holds, 1 a case failed,
// 3 a ranking is broken (all cases complete). Bad input is reported before (exit 2).
int run_study(const Protocol& protocol, const std::filesystem::path& protocol_file, const StudyOptions& options);

// The two ends every scheduler shares (the local workers, the MPI ranks): the study folder with
// the protocol as read; then the summary, the verdict, the report and the exit code.
void prepare_study_folder(const Protocol& protocol, const std::filesystem::path& output);
int finish_study(const Protocol& protocol, const std::filesystem::path& protocol_file, const StudyOptions& options,
                 double wall_s, double worker_seconds, int workers);

// Rebuilds summary.json/csv and the report of an existing study folder (`study report DIR`):
// nothing is run. Returns the same exit codes.
int rebuild_report(const std::filesystem::path& output, bool quiet);

}  // namespace study
