// The order in which a study starts its cases (study/case_runner.hpp, cases_to_run): the
// largest expected work first, so that on a few workers a long case listed last does not run
// alone at the end; cases of equal work keep the protocol's order; complete cases are skipped.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "study/case_runner.hpp"
#include "study/protocol.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

study::Protocol four_cases() {
  return study::parse_protocol(json::parse(R"({
    "name": "order",
    "base": {"mesh": {"h": 0.0625}, "time": {"dt": 0.001, "cycles": 1}},
    "cases": [{"name": "a", "grade": 1, "valve": {"block_deg": 10}},
              {"name": "b", "grade": 2, "valve": {"block_deg": 20}},
              {"name": "fine", "mesh": {"h": 0.03125}, "valve": {"block_deg": 20}},
              {"name": "long", "time": {"cycles": 3}, "valve": {"block_deg": 20}},
              {"name": "sinus", "geometry": {"sinus": true}, "valve": {"block_deg": 20}}],
    "checks": [{"quantity": "el_true", "expected": "increasing"}]
  })"),
                               "order");
}

std::vector<std::string> start_order(const study::Protocol& p, const fs::path& output) {
  std::vector<study::CaseJob> jobs;
  for (const study::CaseSpec& c : p.cases) jobs.push_back({c, output / c.name});
  std::vector<std::string> names;
  for (const std::size_t j : study::cases_to_run(jobs, [](const std::string&) {})) names.push_back(jobs[j].spec.name);
  return names;
}

TEST(StartOrder, TheLargestExpectedWorkStartsFirstAndTiesKeepTheProtocolsOrder) {
  const study::Protocol p = four_cases();
  // The finer mesh: 4 times the cells, 4^1.25 = 5.7 times the work; three cycles: 3 times; the
  // sinus widens the channel to 1.25 cm, 1.25 times the cells (1.32 times the work).
  const double base = study::expected_work(p.cases[0].config);
  EXPECT_NEAR(study::expected_work(p.cases[2].config) / base, 5.66, 0.01);
  EXPECT_NEAR(study::expected_work(p.cases[3].config) / base, 3.0, 1e-9);
  EXPECT_GT(study::expected_work(p.cases[4].config), base);
  EXPECT_DOUBLE_EQ(study::expected_work(p.cases[1].config), base);
  const fs::path output = fs::temp_directory_path() / ("avs_start_order_" + std::to_string(::getpid()));
  fs::remove_all(output);
  EXPECT_EQ(start_order(p, output), (std::vector<std::string>{"fine", "long", "sinus", "a", "b"}));
  fs::remove_all(output);
}

}  // namespace
