#include "reports/fileio.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "reports/error.hpp"

namespace reports {

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ReportError("cannot read " + file.string() + ": missing or unreadable");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ReportError("cannot read " + file.string() + ": read error");
  return std::move(buffer).str();
}

void write_file_atomically(const std::filesystem::path& file, std::string_view content) {
  static std::atomic<unsigned long> counter{0};
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) throw ReportError("cannot create the folder of " + file.string() + ": " + ec.message());
  std::filesystem::path tmp = file;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ReportError("cannot write " + file.string() + ": cannot create " + tmp.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      throw ReportError("cannot write " + file.string() + ": write error");
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw ReportError("cannot write " + file.string() + ": rename failed: " + ec.message());
  }
}

}  // namespace reports
