#include "contract/csv.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <algorithm>
#include <limits>
#include <iterator>
#include <regex>
#include <set>
#include <system_error>

#include "contract/atomic_file.hpp"
#include "contract/error.hpp"

namespace contract {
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
  if (columns.empty()) throw Error("csv columns of " + file.string() + ": at least one column is needed");
  std::set<std::string> names;
  for (const CsvColumn& column : columns) {
    if (!is_identifier(column.name)) {
      throw Error(file.string() + ": csv column name \"" + column.name + "\": expected a non-empty name of [A-Za-z0-9_]");
    }
    if (!is_unit(column.unit)) {
      throw Error(file.string() + ": csv unit of " + column.name + " \"" + column.unit +
                  "\": expected a non-empty unit without , [ ] quotes or line breaks (\"1\" if dimensionless)");
    }
    if (!names.insert(column.name).second)
      throw Error(file.string() + ": csv column name " + column.name + " appears twice");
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

std::string number_text(double value) {
  std::string text;
  append_number(text, value);
  return text;
}

}  // namespace

CsvWriter::CsvWriter(std::filesystem::path file, std::vector<CsvColumn> columns, CsvMode mode, double resume_after)
    : file_(std::move(file)), partial_(file_.string() + ".partial"), columns_(std::move(columns)) {
  validate(file_, columns_);
  std::string header;
  for (std::size_t column = 0; column < columns_.size(); ++column) {
    if (column > 0) header += ',';
    header += columns_[column].name + " [" + columns_[column].unit + "]";
  }
  if (mode == CsvMode::resume || mode == CsvMode::resume_sparse) {
    resume(header, resume_after, mode == CsvMode::resume);
    return;
  }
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

  header += '\n';
  out_ << header;
  out_.flush();
  if (!out_) throw Error("cannot write " + partial_.string() + ": " + errno_text(errno));
}

void CsvWriter::resume(const std::string& header, double resume_after, bool require_record) {
  const std::string where = "cannot resume " + file_.string() + " after " + number_text(resume_after) + ": ";
  std::string text;
  {
    errno = 0;
    std::ifstream in(partial_, std::ios::binary);
    if (!in) throw Error(where + partial_.string() + " cannot be opened: " + errno_text(errno));
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw Error(where + "reading " + partial_.string() + " failed");
  }
  const std::size_t header_end = text.find('\n');
  if (header_end == std::string::npos || text.compare(0, header_end, header) != 0)
    throw Error(where + "the header of " + partial_.string() + " differs from this series' header \"" + header + "\"");
  std::size_t position = header_end + 1, keep = position;
  bool found = false;
  for (long line = 2; position < text.size(); ++line) {
    const std::size_t end = text.find('\n', position);
    if (end == std::string::npos) break;  // a torn last line: the process died while writing it
    const std::size_t field_end = std::min(end, text.find(',', position));
    double key = 0.0;
    const auto parsed = std::from_chars(text.data() + position, text.data() + field_end, key);
    if (parsed.ec != std::errc() || parsed.ptr != text.data() + field_end)
      throw Error(where + partial_.string() + ":" + std::to_string(line) + ": the first value \"" +
                  text.substr(position, field_end - position) + "\" is not a number");
    if (key > resume_after) break;
    if (key == resume_after) found = true;
    keep = end + 1;
    position = end + 1;
  }
  if (!found && require_record) throw Error(where + partial_.string() + " has no record at " + number_text(resume_after));
  std::error_code error;
  std::filesystem::resize_file(partial_, keep, error);
  if (error) throw Error(where + "cannot truncate " + partial_.string() + ": " + error.message());
  errno = 0;
  out_.open(partial_, std::ios::out | std::ios::app | std::ios::binary);
  if (!out_) throw Error("cannot write " + partial_.string() + ": " + errno_text(errno));
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::append(std::span<const double> row) {
  if (committed_) throw Error("cannot append to " + file_.string() + ": the series was already committed");
  if (row.size() != columns_.size()) {
    throw Error("csv row of " + file_.string() + ": " + std::to_string(row.size()) + " values, expected " +
                std::to_string(columns_.size()) + " (one per column)");
  }
  std::string line;
  for (std::size_t column = 0; column < row.size(); ++column) {
    if (column > 0) line += ',';
    append_number(line, row[column]);
  }
  line += '\n';
  errno = 0;
  out_ << line;
  out_.flush();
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

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

bool parse_number(std::string_view text, double& value) {
  if (text == "nan" || text == "-nan") {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (text == "inf") {
    value = std::numeric_limits<double>::infinity();
    return true;
  }
  if (text == "-inf") {
    value = -std::numeric_limits<double>::infinity();
    return true;
  }
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

bool CsvTable::has(std::string_view name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

const std::vector<double>& CsvTable::column(std::string_view name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return columns[c];
  throw Error(file.string() + ": no column '" + std::string(name) + "'");
}

const std::string& CsvTable::unit(std::string_view name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return units[c];
  throw Error(file.string() + ": no column '" + std::string(name) + "'");
}

CsvTable read_csv(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  CsvTable table;
  table.file = file;
  std::size_t pos = 0;
  std::size_t line_no = 0;
  static const std::regex header_field(R"(^([A-Za-z0-9_]+) \[([^\[\],]+)\]$)");
  auto fail = [&](const std::string& why) {
    throw Error(file.string() + ":" + std::to_string(line_no) + ": " + why);
  };
  std::vector<double> row;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_no == 1) {
      for (std::string_view field : split(line)) {
        std::match_results<std::string_view::const_iterator> m;
        if (!std::regex_match(field.begin(), field.end(), m, header_field))
          fail("bad header field '" + std::string(field) + "' (expected 'name [unit]')");
        table.names.push_back(m[1].str());
        table.units.push_back(m[2].str());
      }
      table.columns.assign(table.names.size(), {});
      continue;
    }
    if (line.empty()) {
      if (pos >= text.size()) break;
      fail("empty record");
    }
    const auto fields = split(line);
    if (fields.size() != table.names.size())
      fail("record has " + std::to_string(fields.size()) + " values, header has " +
           std::to_string(table.names.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0;
      if (!parse_number(fields[c], v)) fail("not a number: '" + std::string(fields[c]) + "'");
      table.columns[c].push_back(v);
    }
  }
  if (line_no == 0) throw Error(file.string() + ": empty file (no header)");
  return table;
}

}  // namespace contract
