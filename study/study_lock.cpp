#include "study/study_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace study {

namespace fs = std::filesystem;

StudyLock::StudyLock(const fs::path& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw OutputFolderError(folder.string() + ": cannot create the output folder: " + ec.message());
  const fs::path file = folder / kFileName;
  fd_ = open(file.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd_ < 0) throw OutputFolderError(file.string() + ": cannot create the lock file: " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    std::string holder;
    char buffer[32] = {};
    if (pread(fd_, buffer, sizeof(buffer) - 1, 0) > 0) holder = std::string(" (pid ") + buffer + ")";
    close(fd_);
    fd_ = -1;
    if (error == EWOULDBLOCK)
      throw OutputFolderError(file.string() + ": another study is running on this output folder" + holder +
                              "; wait for it to finish or use another --output");
    throw OutputFolderError(file.string() + ": cannot lock: " + std::strerror(error));
  }
  const std::string pid = std::to_string(getpid());
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    close(fd_);
    fd_ = -1;
    throw OutputFolderError(file.string() + ": cannot write the lock file: " + std::strerror(error));
  }
}

StudyLock::~StudyLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock; the file stays (removing it would race a newcomer)
}

}  // namespace study
