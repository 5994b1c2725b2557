// The seams between components, checked on the sources themselves (docs/architecture.md):
// study/ reaches the engine through its entry headers only; reports/ and contract/ include no
// solver code; no file of study/ or reports/ finds a column of a result file by a string literal
// (columns are found by record member, contract/records.hpp, so a column name is spelled once).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = fs::path(AVS_TEST_DATA_DIR).parent_path().parent_path();

std::vector<fs::path> sources_of(const std::string& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(kRoot / folder))
    if (e.path().extension() == ".cpp" || e.path().extension() == ".hpp") files.push_back(e.path());
  EXPECT_FALSE(files.empty()) << folder;
  return files;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The project headers a file includes ("engine/run/run.hpp", ...).
std::vector<std::string> includes_of(const fs::path& file) {
  static const std::regex include(R"re(#include "([^"]+)")re");
  const std::string text = text_of(file);
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), include); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

TEST(Seams, StudyReachesTheEngineThroughItsEntryHeadersOnly) {
  const std::set<std::string> entry{"engine/run/run.hpp", "engine/run/case_input.hpp", "engine/run/observer.hpp",
                                    "engine/bodyfitted/body_fitted.hpp",
                                    "engine/probes/line_probe.hpp", "engine/common/errors.hpp"};
  int checked = 0;
  for (const fs::path& file : sources_of("study"))
    for (const std::string& header : includes_of(file))
      if (header.rfind("engine/", 0) == 0) {
        EXPECT_TRUE(entry.count(header)) << file.filename() << " includes " << header;
        ++checked;
      }
  EXPECT_GT(checked, 0);
}

TEST(Seams, ReportsAndResultsLinkNoSolver) {
  for (const char* folder : {"reports", "contract"})
    for (const fs::path& file : sources_of(folder))
      for (const std::string& header : includes_of(file)) {
        EXPECT_NE(header.rfind("engine/", 0), 0u) << file << " includes " << header;
        EXPECT_NE(header.rfind("study/", 0), 0u) << file << " includes " << header;
      }
  for (const fs::path& file : sources_of("contract"))
    for (const std::string& header : includes_of(file))
      EXPECT_EQ(header.rfind("contract/", 0), 0u) << file << " includes " << header;
}

TEST(Seams, NoResultFileColumnIsLookedUpByItsSpelling) {
  static const std::regex by_name(R"re(\.column\("|\.has\(")re");
  for (const char* folder : {"study", "reports"})
    for (const fs::path& file : sources_of(folder)) {
      const std::string text = text_of(file);
      EXPECT_FALSE(std::regex_search(text, by_name)) << file << " looks a column up by a string literal";
    }
}

}  // namespace
