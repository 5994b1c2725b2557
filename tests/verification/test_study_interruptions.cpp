// Broken runs (issue 13, docs/robustness.md): the study driver killed with SIGKILL, stopped with
// SIGINT or SIGTERM, and a worker killed, each at another moment of one study folder; every
// rerun continues from what is there, and the last one ends with the summary of an
// uninterrupted run, number for number (json equality: a resumed case is bit-identical, numerics.md).
// The signals are sent when the folder shows the moment (a checkpoint, a finished case), not
// after fixed delays, so the test means the same on a slow and a fast machine.
#include <gtest/gtest.h>

#include <fstream>

#include "support/study_process.hpp"

namespace {

using namespace test_support;
using nlohmann::json;

class StudyInterruptions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    protocol_ = scratch("robust_protocol").string() + ".json";
    std::ofstream(protocol_) << small_study_protocol().dump(2);
    reference_ = scratch("robust_reference");
    StudyProcess run({protocol_, "-o", reference_.string(), "-j", "2", "--no-report"}, reference_.string() + ".log");
    reference_code_ = run.wait(600);
  }
  static void TearDownTestSuite() {
    fs::remove_all(reference_);
    fs::remove(protocol_);
  }
  // A run of the folder at -j 1 (cases queue behind each other).
  static StudyProcess start(const fs::path& folder) {
    return StudyProcess({protocol_, "-o", folder.string(), "-j", "1", "--no-report"}, folder.string() + ".log");
  }
  static inline std::string protocol_;
  static inline fs::path reference_;
  static inline int reference_code_ = -1;
};

bool has(const fs::path& file) { return fs::exists(file); }
bool complete(const fs::path& folder) {
  return has(folder / "status.json") && read_text(folder / "status.json").find("\"complete\"") != std::string::npos;
}

}  // namespace

TEST_F(StudyInterruptions, TheReferenceRunCompletes) {
  ASSERT_TRUE(reference_code_ == 0 || reference_code_ == 3) << read_text(reference_.string() + ".log");
  for (const char* c : {"g1", "g2", "g3"}) EXPECT_TRUE(complete(reference_ / c)) << c;
}

TEST_F(StudyInterruptions, SigintAndSigtermWithQueuedCasesExit130Promptly) {
  // They printed "interrupted" and never exited: the scheduler waited for the queued cases.
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path folder = scratch("interrupt_" + std::to_string(sig));
    StudyProcess run = start(folder);
    ASSERT_TRUE(wait_until([&] { return has(folder / "g1" / "status.json"); }, 120)) << run.output();
    run.signal(sig);
    const auto sent = Clock::now();
    EXPECT_EQ(run.wait(30), 130) << run.output();
    // Promptly: the worker is stopped with SIGTERM at once (SIGKILL after 10 s at the latest).
    EXPECT_LT(std::chrono::duration<double>(Clock::now() - sent).count(), 12.0);
    EXPECT_NE(run.output().find("interrupted"), std::string::npos) << run.output();
    EXPECT_FALSE(has(folder / "g3")) << "a queued case was started after the signal";
    EXPECT_TRUE(lock_is_free(folder));
    fs::remove_all(folder);
  }
}

TEST_F(StudyInterruptions, KilledAtSeveralMomentsTheRerunsEndWithTheSameNumbers) {
  ASSERT_TRUE(reference_code_ == 0 || reference_code_ == 3);
  const fs::path folder = scratch("kill_moments");

  {  // 1. SIGKILL of the driver in the middle of the first case (it has a checkpoint).
    StudyProcess run = start(folder);
    ASSERT_TRUE(wait_until([&] { return has(folder / "g1" / "checkpoint.bin"); }, 120)) << run.output();
    run.signal(SIGKILL);
    EXPECT_EQ(run.wait(10), -SIGKILL);
    // Its worker dies with it (PR_SET_PDEATHSIG): the folder is free for a rerun at once, not
    // when the orphaned case would have finished (seconds later).
    EXPECT_TRUE(wait_until([&] { return lock_is_free(folder); }, 1.0)) << "a worker outlived the killed driver";
  }
  {  // 2. SIGTERM while the second case runs, the third queued.
    StudyProcess run = start(folder);
    ASSERT_TRUE(wait_until([&] { return has(folder / "g2" / "status.json"); }, 120)) << run.output();
    EXPECT_TRUE(complete(folder / "g1")) << run.output();
    run.signal(SIGTERM);
    EXPECT_EQ(run.wait(30), 130) << run.output();
  }
  {  // 3. SIGKILL of a worker: its case fails with the signal as the reason, the others go on.
    StudyProcess run = start(folder);
    ASSERT_TRUE(wait_until([&] { return has(folder / "g2" / "checkpoint.bin") && !run.workers().empty(); }, 120))
        << run.output();
    for (const pid_t worker : run.workers()) kill(worker, SIGKILL);
    EXPECT_EQ(run.wait(300), 1) << run.output();
    EXPECT_NE(run.output().find("g2: FAILED: worker terminated by signal"), std::string::npos) << run.output();
    EXPECT_TRUE(complete(folder / "g3")) << run.output();
  }
  {  // 4. SIGINT right at the start, as the finished cases are checked (before main() has run,
     // while the shared libraries load, the signal's default action still ends the process).
    StudyProcess run = start(folder);
    ASSERT_TRUE(wait_until([&] { return run.output().find("study robust:") != std::string::npos; }, 60));
    run.signal(SIGINT);
    EXPECT_EQ(run.wait(30), 130) << run.output();
  }
  {  // 5. SIGKILL of the driver between two cases: the moment g1 is found complete and g2 restarts.
    StudyProcess run = start(folder);
    ASSERT_TRUE(wait_until([&] { return has(folder / "g2" / "case.json") && !run.workers().empty(); }, 120))
        << run.output();
    run.signal(SIGKILL);
    run.wait(10);
  }
  ASSERT_TRUE(wait_until([&] { return lock_is_free(folder); }, 1.0));
  StudyProcess last = start(folder);
  EXPECT_EQ(last.wait(600), reference_code_) << last.output();
  EXPECT_EQ(summary_numbers(folder), summary_numbers(reference_));
  fs::remove_all(folder);
}
