// The study across MPI ranks (study/mpi_run.hpp): `mpirun -n 3 study PROTOCOL` (one scheduling
// rank, two case ranks) writes the same summary numbers as the local workers, exact to the last
// bit (each case is the same single-threaded computation), with the same exit code, and a rerun
// under MPI skips every complete case. Skipped when the study was built without MPI or mpirun
// is not on the PATH.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sys/wait.h>
#include <unistd.h>
#include <string>

#include "study/json_io.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kProtocol = fs::path(AVS_TEST_DATA_DIR) / "mpi_small.json";

int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("avs_mpi_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// The part of summary.json that the scheduler must not change: every case's status and numbers.
json cases_of(const fs::path& folder) {
  json out = json::array();
  const json summary = study::read_json_file(folder / "summary.json");
  for (const json& c : summary.at("cases"))
    out.push_back({{"name", c.at("name")}, {"status", c.at("status")}, {"quantities", c.value("quantities", json())}});
  return out;
}

}  // namespace

TEST(StudyMpi, RanksWriteTheSameSummaryAsLocalWorkersAndARerunSkips) {
#if !AVS_HAVE_MPI
  GTEST_SKIP() << "built without MPI";
#else
  if (run("command -v mpirun > /dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not found";
  const std::string study = AVS_STUDY_EXE;
  const fs::path local = fresh("local"), ranks = fresh("ranks");
  ASSERT_EQ(run(study + " " + kProtocol.string() + " -q --no-report -j 2 -o " + local.string()), 0);
  // As root (CI), Open MPI needs both variables; --oversubscribe: three ranks on two cores.
  const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n 3 ";
  const std::string log = (fs::temp_directory_path() / ("avs_mpi_log_" + std::to_string(::getpid()))).string();
  ASSERT_EQ(run(mpirun + study + " " + kProtocol.string() + " --no-report -o " + ranks.string() + " > " + log + " 2>&1"), 0);
  const json a = cases_of(local), b = cases_of(ranks);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a, b);  // exact: the same computation on either scheduler
  for (const json& c : b) EXPECT_EQ(c.at("status"), "complete") << c.at("name");
  // A rerun under MPI finds every case complete and computes nothing.
  ASSERT_EQ(run(mpirun + study + " " + kProtocol.string() + " --no-report -o " + ranks.string() + " > " + log + " 2>&1"), 0);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const json& c : b)
    EXPECT_NE(text.find(c.at("name").get<std::string>() + ": complete, same configuration and code: skipped"),
              std::string::npos) << text;
  EXPECT_EQ(text.find("started on rank"), std::string::npos) << text;
  fs::remove_all(local);
  fs::remove_all(ranks);
  fs::remove(log);
#endif
}
