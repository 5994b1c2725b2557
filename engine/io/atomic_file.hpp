#pragma once
// Atomic file output: content goes to a temporary file beside the target, which is renamed over
// the target only when complete, so a reader never sees a half-written file.
#include <filesystem>
#include <functional>
#include <ostream>

namespace engine {

// Calls write(out) on a temporary file in the target's folder ("<file>.tmp.<pid>.<counter>"),
// flushes it, and renames it to `file`; missing parent folders are created. Throws engine::Error
// naming the file and the reason if creating, writing (a failed stream state counts), closing or
// renaming fails. An exception thrown by `write` itself is propagated unchanged. In every failure
// the temporary is removed and an existing `file` keeps its old content.
void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write,
                           bool binary = false);

}  // namespace engine
