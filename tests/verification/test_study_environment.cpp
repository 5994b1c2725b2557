// Runs that survive their environment (issue 13, docs/robustness.md): two studies on one output
// folder (the second refuses at once: a lock in the folder), a read-only output folder and a
// full disk (a clear error naming the file; the rerun on a freed disk gives the summary of an
// undisturbed run, so no half-written file was taken for a finished one). The disk cases run
// `study` in a private mount namespace on a small tmpfs (unshare -m, as root: CI and the
// developers' machines); where that is not allowed they are skipped, saying so.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "support/study_process.hpp"

namespace {

using namespace test_support;

class StudyEnvironment : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    protocol_ = scratch("environment_protocol").string() + ".json";
    std::ofstream(protocol_) << small_study_protocol().dump(2);
    reference_ = scratch("environment_reference");
    StudyProcess run({protocol_, "-o", reference_.string(), "-j", "2", "--no-report"}, reference_.string() + ".log");
    reference_code_ = run.wait(600);
  }
  static void TearDownTestSuite() {
    fs::remove_all(reference_);
    fs::remove(protocol_);
  }
  static bool can_mount() { return std::system("unshare -m true > /dev/null 2>&1") == 0; }
  // `script` run by sh in a private mount namespace; $STUDY, $PROTOCOL and $DIR (an empty folder
  // for the tmpfs) are set.
  static int in_namespace(const std::string& script, const fs::path& dir, const fs::path& log) {
    fs::create_directories(dir);
    StudyProcess run({"-m", "env", "STUDY=" + std::string(AVS_STUDY_EXE), "PROTOCOL=" + protocol_,
                      "DIR=" + dir.string(), "sh", "-c", script},
                     log, {"unshare"});
    return run.wait(600);
  }
  static inline std::string protocol_;
  static inline fs::path reference_;
  static inline int reference_code_ = -1;
};

}  // namespace

TEST_F(StudyEnvironment, ASecondStudyOnTheSameFolderRefusesAtOnce) {
  // Both ran and corrupted each other's files (duplicated steps in series.csv, wrong indices).
  ASSERT_TRUE(reference_code_ == 0 || reference_code_ == 3) << read_text(reference_.string() + ".log");
  const fs::path folder = scratch("two_studies");
  StudyProcess first({protocol_, "-o", folder.string(), "-j", "2", "--no-report"}, folder.string() + ".first.log");
  ASSERT_TRUE(wait_until([&] { return first.output().find("started") != std::string::npos; }, 60)) << first.output();
  const auto start = Clock::now();
  StudyProcess second({protocol_, "-o", folder.string(), "-j", "2", "--no-report"}, folder.string() + ".second.log");
  EXPECT_EQ(second.wait(30), 2) << second.output();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 10.0);  // at once, not after the first
  EXPECT_NE(second.output().find(".study.lock: another study is running on this output folder (pid " +
                                 std::to_string(first.pid()) + ")"),
            std::string::npos)
      << second.output();
  StudyProcess report({"report", folder.string()}, folder.string() + ".report.log");
  EXPECT_EQ(report.wait(30), 2) << report.output();  // nor may `study report` rewrite it meanwhile
  EXPECT_EQ(first.wait(600), reference_code_) << first.output();
  EXPECT_EQ(summary_numbers(folder), summary_numbers(reference_));
  // Finished, the lock is free again: a rerun skips every case.
  StudyProcess rerun({protocol_, "-o", folder.string(), "--no-report"}, folder.string() + ".rerun.log");
  EXPECT_EQ(rerun.wait(120), reference_code_) << rerun.output();
  EXPECT_NE(rerun.output().find("g3: complete, same configuration and code: skipped"), std::string::npos);
  fs::remove_all(folder);
}

TEST_F(StudyEnvironment, AReadOnlyOutputFolderIsAClearErrorNamingTheFile) {
  if (!can_mount()) GTEST_SKIP() << "unshare -m is not allowed here (needs root): the read-only mount cannot be made";
  const fs::path dir = scratch("read_only"), log = dir.string() + ".log";
  const int code = in_namespace("mount -t tmpfs -o ro,size=1m tmpfs \"$DIR\" && exec \"$STUDY\" \"$PROTOCOL\" -o \"$DIR\" --no-report",
                                dir, log);
  EXPECT_EQ(code, 2) << read_text(log);  // nothing was run
  EXPECT_NE(read_text(log).find(dir.string() + "/.study.lock: cannot create the lock file: Read-only file system"),
            std::string::npos)
      << read_text(log);
  fs::remove_all(dir);
}

TEST_F(StudyEnvironment, AFullDiskFailsCasesNamingTheFileAndTheRerunCompletesThem) {
  if (!can_mount()) GTEST_SKIP() << "unshare -m is not allowed here (needs root): the small tmpfs cannot be made";
  ASSERT_TRUE(reference_code_ == 0 || reference_code_ == 3);
  // 2 MB hold about one case of the three (1.7 MB each): the others run out of space mid-case.
  const fs::path dir = scratch("full_disk"), log = dir.string() + ".log", keep = scratch("full_disk_result");
  const std::string script =
      "mount -t tmpfs -o size=2m tmpfs \"$DIR\" || exit 99\n"
      "\"$STUDY\" \"$PROTOCOL\" -o \"$DIR/out\" -j 1 --no-report; echo \"first exit $?\"\n"
      "mount -o remount,size=64m \"$DIR\" || exit 98\n"
      "\"$STUDY\" \"$PROTOCOL\" -o \"$DIR/out\" -j 1 --no-report; echo \"second exit $?\"\n"
      "cp -r \"$DIR/out\" " + keep.string() + "\n";
  EXPECT_EQ(in_namespace(script, dir, log), 0) << read_text(log);
  const std::string output = read_text(log);
  EXPECT_NE(output.find("first exit 1"), std::string::npos) << output;
  EXPECT_NE(output.find("FAILED: cannot write " + dir.string() + "/out/g"), std::string::npos) << output;  // names the file
  EXPECT_NE(output.find("No space left on device"), std::string::npos) << output;
  EXPECT_NE(output.find("second exit " + std::to_string(reference_code_)), std::string::npos) << output;
  EXPECT_EQ(summary_numbers(keep), summary_numbers(reference_));
  fs::remove_all(dir);
  fs::remove_all(keep);
}

TEST_F(StudyEnvironment, AWorkerPastItsMemoryLimitFailsAloneWithTheReason) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer build: limits.memory_mb is not applied (ASan reserves terabytes of address space)";
#endif
  // The study's own address space is about 300-450 MB (measured: 100 and 300 MB fail at setup,
  // 450 MB runs this h = 1/16 case): 100 MB stands for an oversized mesh on a small machine.
  nlohmann::json protocol = small_study_protocol();
  protocol["cases"][1]["limits"] = {{"memory_mb", 100}};
  const fs::path file = scratch("memory_protocol").string() + ".json", folder = scratch("memory");
  std::ofstream(file) << protocol.dump();
  StudyProcess run({file.string(), "-o", folder.string(), "-j", "2", "--no-report"}, folder.string() + ".log");
  EXPECT_EQ(run.wait(600), 1) << run.output();
  EXPECT_NE(run.output().find("g2: FAILED: out of memory: the case needs more than limits.memory_mb = 100 MB"),
            std::string::npos)
      << run.output();
  // The terminal told "exit code 3" when the exit code was 1.
  EXPECT_EQ(run.output().find("(exit code 3)"), std::string::npos) << run.output();
  EXPECT_NE(run.output().find("(exit code 1: a case failed"), std::string::npos) << run.output();
  for (const char* done : {"g1", "g3"})
    EXPECT_NE(read_text(folder / done / "status.json").find("\"complete\""), std::string::npos) << done;
  fs::remove_all(folder);
  fs::remove(file);
}
