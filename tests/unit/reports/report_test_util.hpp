#pragma once
// Shared by the report tests: a synthetic study folder in a fresh temporary directory.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "support/synthetic_study.hpp"

namespace report_test {

inline std::filesystem::path fresh_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("avs_reports_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace report_test
