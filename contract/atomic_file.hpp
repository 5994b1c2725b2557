#pragma once
// Whole-file input and atomic output: content goes to a temporary file beside the target, which
// is renamed over the target only when complete, so a reader never sees a half-written file
// (docs/results.md "Atomic replacement").
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace contract {

// Calls write(out) on a temporary file in the target's folder ("<file>.tmp.<pid>.<counter>"),
// flushes it, and renames it to `file`; missing parent folders are created. Throws
// contract::Error naming the file and the reason if creating, writing (a failed stream state
// counts), closing or renaming fails. An exception thrown by `write` itself is propagated
// unchanged. In every failure the temporary is removed and an existing `file` keeps its old
// content.
void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write,
                           bool binary = false);
// The same with the bytes of `content`.
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

// The bytes of `file`; throws contract::Error naming it when it is missing or unreadable.
std::string read_file(const std::filesystem::path& file);

}  // namespace contract
