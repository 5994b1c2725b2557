#pragma once
// One study at a time per output folder: `<output>/.study.lock`, held with flock(2) for as long
// as the driver (and its workers, which inherit it) live; the kernel releases it when they die,
// whatever kills them, so a stale lock file never blocks a rerun. A second study on the same
// folder refuses at once (exit code 2) instead of interleaving its writes with the first one's.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace study {

// The output folder cannot be used: it cannot be created or written, or another study holds it.
// Nothing has been run (exit code 2).
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StudyLock {
 public:
  // Creates the folder when needed, then takes the lock or throws OutputFolderError.
  explicit StudyLock(const std::filesystem::path& folder);
  ~StudyLock();
  StudyLock(const StudyLock&) = delete;
  StudyLock& operator=(const StudyLock&) = delete;

  static constexpr const char* kFileName = ".study.lock";

 private:
  int fd_ = -1;
};

}  // namespace study
