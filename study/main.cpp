// `study`: the command-line driver. `study PROTOCOL.json` runs every case of a protocol
// (docs/protocols.md) concurrently and writes the results (docs/results.md), the summary with
// the ranking guard, and the HTML report; `study report DIR` rebuilds summary and report of an
// existing study folder without running anything; `study schema` prints the protocol's JSON Schema
// (for editors), `study schema --markdown` the key tables of docs/protocols.md; `study cycles
// CASE_FOLDER` prints the indices of every recorded cycle of a case as CSV.
// Exit codes: 0 success, 1 a case failed, 2 invalid input or usage, or an output folder that cannot be
// used (read-only, or held by another study): nothing was run; 3 a broken ranking,
// 130 interrupted (finished cases are kept, the others resume on a rerun).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "engine/common/errors.hpp"
#include "study/case_runner.hpp"
#include "study/cycle_table.hpp"
#include "study/protocol.hpp"
#include "study/schema.hpp"
#include "study/mpi_run.hpp"
#include "study/study_lock.hpp"
#include "study/study_run.hpp"

// OpenBLAS's thread count, when OpenBLAS provides the BLAS (weak: absent with another BLAS).
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

int main(int argc, char** argv) {
  study::install_interrupt_handlers();
  // One worker per core, each single-threaded: the BLAS must not spawn threads of its own.
  setenv("OPENBLAS_NUM_THREADS", "1", 1);
  setenv("OMP_NUM_THREADS", "1", 1);
  if (openblas_set_num_threads) openblas_set_num_threads(1);
  // Under mpirun / srun every rank runs this program (study/mpi_run.hpp).
  const bool mpi = study::launched_by_mpi();
  if (mpi) study::mpi_begin(&argc, &argv);
  struct MpiEnd {
    bool on;
    ~MpiEnd() {
      if (on) study::mpi_end();
    }
  } mpi_end{mpi};
  const bool driver = !mpi || study::mpi_rank() == 0;

  CLI::App app{"Aortic valve stenosis study harness: runs the cases of a JSON protocol (docs/protocols.md), computes "
               "the clinical indices next to the true energy loss, checks that they rank the stenosis grades, and "
               "writes an HTML report."};
  app.set_version_flag("--version", "study " + study::code_version());
  std::filesystem::path protocol_file, output, report_dir;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  int jobs = static_cast<int>(cores);
  bool quiet = false, no_report = false;
  // Not checked by CLI11: an unreadable protocol is reported by the protocol reader (exit code 2).
  app.add_option("protocol", protocol_file, "protocol file (JSON), e.g. protocols/stenosis_grades.json");
  app.add_option("-o,--output", output, "study folder (default results/<protocol name>)");
  app.add_option("-j,--jobs", jobs, "cases run at once (one single-threaded worker each)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "no progress display");
  app.add_flag("--no-report", no_report, "do not write the HTML report");
  CLI::App* report = app.add_subcommand("report", "rebuild summary and HTML report of an existing study folder");
  report->add_option("folder", report_dir, "study folder (holds protocol.json and summary.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  CLI::App* cycles = app.add_subcommand("cycles", "print the indices of every recorded cycle of a case (CSV)");
  std::filesystem::path case_dir;
  cycles->add_option("case_folder", case_dir, "a case's folder (holds case.json, sections.csv, series.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  CLI::App* schema = app.add_subcommand("schema", "print the protocol's JSON Schema (draft 2020-12), for editors");
  bool markdown = false;
  schema->add_flag("--markdown", markdown, "print the key tables of docs/protocols.md instead");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or the usage error
    return code == 0 ? 0 : 2;      // a usage error is invalid input
  }

  try {
    if (!driver && (report->parsed() || schema->parsed() || cycles->parsed())) return 0;  // one rank writes
    if (report->parsed()) return study::rebuild_report(report_dir, quiet);
    if (cycles->parsed()) {
      const std::string text = study::cycle_table_csv(case_dir);
      std::fwrite(text.data(), 1, text.size(), stdout);
      return 0;
    }
    if (schema->parsed()) {
      const std::string text = markdown ? study::markdown_key_tables() : study::protocol_json_schema().dump(2) + "\n";
      std::fwrite(text.data(), 1, text.size(), stdout);
      return 0;
    }
    if (protocol_file.empty()) {
      std::fprintf(stderr, "study: a protocol file is required (study --help)\n");
      return 2;
    }
    const study::Protocol protocol = study::read_protocol(protocol_file);
    study::StudyOptions options;
    options.output = output.empty() ? std::filesystem::path("results") / protocol.name : output;
    options.jobs = jobs;
    options.quiet = quiet;
    options.report = !no_report;
    if (mpi && study::mpi_size() > 1) {
      options.quiet = quiet || !driver;
      return study::run_study_mpi(protocol, protocol_file, options);
    }
    return study::run_study(protocol, protocol_file, options);
  } catch (const study::ProtocolError& e) {
    std::fprintf(stderr, "study: invalid protocol: %s\n", e.what());
    return 2;
  } catch (const study::OutputFolderError& e) {
    std::fprintf(stderr, "study: nothing was run: %s\n", e.what());
    return 2;
  } catch (const engine::InvalidInput& e) {
    std::fprintf(stderr, "study: invalid input: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "study: failed: %s\n", e.what());
    return 1;
  }
}
