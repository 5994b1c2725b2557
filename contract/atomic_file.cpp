#include "contract/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "contract/error.hpp"

namespace contract {
namespace {

// The pid separates processes writing into the same folder, the counter separates threads and
// successive writes of one process, so two writers never share a temporary.
std::filesystem::path temporary_beside(const std::filesystem::path& file) {
  static std::atomic<unsigned long> counter{0};
  std::string name = file.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                     std::to_string(counter.fetch_add(1));
  return file.parent_path() / name;
}

// errno is only meaningful when the failing call set it; 0 means the library gave no reason.
std::string errno_text(int error) {
  return error != 0 ? std::strerror(error) : "unknown I/O error";
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& reason) {
  throw Error("cannot write " + file.string() + ": " + reason);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write,
                           bool binary) {
  std::error_code error;
  if (file.has_parent_path()) {
    std::filesystem::create_directories(file.parent_path(), error);
    if (error) fail(file, "cannot create folder " + file.parent_path().string() + ": " + error.message());
  }

  const std::filesystem::path temporary = temporary_beside(file);
  const auto discard_temporary = [&temporary] {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  };

  errno = 0;
  std::ofstream out(temporary, binary ? std::ios::out | std::ios::trunc | std::ios::binary
                                      : std::ios::out | std::ios::trunc);
  if (!out) fail(file, "cannot create temporary " + temporary.string() + ": " + errno_text(errno));

  // Cleared before the writer so that a failed write() syscall, inside it or at the flush below,
  // is the one errno reports.
  errno = 0;
  try {
    write(out);
  } catch (...) {
    // The writer's own exception says best what went wrong; only the temporary is ours to undo.
    out.close();
    discard_temporary();
    throw;
  }

  out.flush();
  if (!out) {
    const int write_error = errno;
    out.close();
    discard_temporary();
    fail(file, "write failed: " + errno_text(write_error));
  }
  out.close();
  if (out.fail()) {
    const int close_error = errno;
    discard_temporary();
    fail(file, "close failed: " + errno_text(close_error));
  }

  std::filesystem::rename(temporary, file, error);
  if (error) {
    discard_temporary();
    fail(file, "cannot rename " + temporary.string() + ": " + error.message());
  }
}

void write_file_atomically(const std::filesystem::path& file, std::string_view content) {
  write_file_atomically(
      file, [content](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); },
      true);
}

std::string read_file(const std::filesystem::path& file) {
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string() + ": " + errno_text(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error("cannot read " + file.string() + ": read error");
  return std::move(buffer).str();
}

}  // namespace contract
