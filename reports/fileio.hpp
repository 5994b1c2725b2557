#pragma once
// Whole-file input and atomic output (temporary file beside the target + rename, like the rest of
// the study: docs/results.md "Atomic replacement").
#include <filesystem>
#include <string>
#include <string_view>

namespace reports {

// The bytes of `file`; throws ReportError naming it when it is missing or unreadable.
std::string read_file(const std::filesystem::path& file);

// Writes `content` to "<file>.tmp.<pid>.<counter>" and renames it over `file`; creates missing
// parent folders. Throws ReportError naming the file on failure (the temporary is removed).
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

}  // namespace reports
