#include "engine/io/csv_writer.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <set>
#include <system_error>

#include "engine/common/errors.hpp"

namespace engine {
namespace {

bool is_identifier(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
    const bool digit = c >= '0' && c <= '9';
    if (!letter && !digit && c != '_') return false;
  }
  return true;
}

// A unit is free text inside "[...]", so it must not end the bracket, the field or the line.
bool is_unit(const std::string& unit) {
  return !unit.empty() && unit.find_first_of(",[]\r\n\"") == std::string::npos;
}

void validate(const std::filesystem::path& file, const std::vector<CsvColumn>& columns) {
  if (columns.empty()) throw InvalidInput("csv columns of " + file.string(), "0", "at least one column is needed");
  std::set<std::string> names;
  for (const CsvColumn& column : columns) {
    if (!is_identifier(column.name)) {
      throw InvalidInput("csv column name", "\"" + column.name + "\"", "expected a non-empty name of [A-Za-z0-9_]");
    }
    if (!is_unit(column.unit)) {
      throw InvalidInput("csv unit of " + column.name, "\"" + column.unit + "\"",
                         "expected a non-empty unit without , [ ] quotes or line breaks (\"1\" if dimensionless)");
    }
    if (!names.insert(column.name).second) throw InvalidInput("csv column name", column.name, "appears twice");
  }
}

// Shortest text that reads back to the same double (std::to_chars is locale independent);
// non-finite values get the spellings strtod accepts.
void append_number(std::string& line, double value) {
  if (std::isnan(value)) {
    line += "nan";
  } else if (std::isinf(value)) {
    line += value > 0 ? "inf" : "-inf";
  } else {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    line.append(text, result.ptr);
  }
}

// errno is only meaningful when the failing call set it; 0 means the library gave no reason.
std::string errno_text(int error) {
  return error != 0 ? std::strerror(error) : "unknown I/O error";
}

}  // namespace

CsvWriter::CsvWriter(std::filesystem::path file, std::vector<CsvColumn> columns)
    : file_(std::move(file)), partial_(file_.string() + ".partial"), columns_(std::move(columns)) {
  validate(file_, columns_);
  if (file_.has_parent_path()) {
    std::error_code error;
    std::filesystem::create_directories(file_.parent_path(), error);
    if (error) {
      throw Error("cannot write " + file_.string() + ": cannot create folder " + file_.parent_path().string() +
                  ": " + error.message());
    }
  }
  errno = 0;
  out_.open(partial_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out_) throw Error("cannot write " + partial_.string() + ": " + errno_text(errno));

  std::string header;
  for (std::size_t column = 0; column < columns_.size(); ++column) {
    if (column > 0) header += ',';
    header += columns_[column].name + " [" + columns_[column].unit + "]";
  }
  header += '\n';
  out_ << header;
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::append(std::span<const double> row) {
  if (committed_) throw Error("cannot append to " + file_.string() + ": the series was already committed");
  if (row.size() != columns_.size()) {
    throw InvalidInput("csv row of " + file_.string(), std::to_string(row.size()) + " values",
                       "expected " + std::to_string(columns_.size()) + " (one per column)");
  }
  std::string line;
  for (std::size_t column = 0; column < row.size(); ++column) {
    if (column > 0) line += ',';
    append_number(line, row[column]);
  }
  line += '\n';
  errno = 0;
  out_ << line;
  if (!out_) throw Error("cannot write " + partial_.string() + ": " + errno_text(errno));
}

void CsvWriter::commit() {
  if (committed_) throw Error("cannot commit " + file_.string() + ": the series was already committed");
  // Whatever happens below, the stream is finished: later appends must not reopen it.
  committed_ = true;
  errno = 0;
  out_.flush();
  const int flush_error = errno;
  const bool flushed = static_cast<bool>(out_);
  out_.close();
  if (!flushed || out_.fail()) {
    throw Error("cannot write " + partial_.string() + ": " + errno_text(flushed ? errno : flush_error));
  }
  std::error_code error;
  std::filesystem::rename(partial_, file_, error);
  if (error) throw Error("cannot rename " + partial_.string() + " to " + file_.string() + ": " + error.message());
}

}  // namespace engine
