#include "reports/csv.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <regex>

#include "reports/error.hpp"
#include "reports/fileio.hpp"

namespace reports {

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
  const std::string s(text);
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

}  // namespace

bool CsvTable::has(const std::string& name) const {
  for (const auto& n : names)
    if (n == name) return true;
  return false;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return columns[c];
  throw ReportError(file.string() + ": no column '" + name + "'");
}

const std::string& CsvTable::unit(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return units[c];
  throw ReportError(file.string() + ": no column '" + name + "'");
}

CsvTable read_csv(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  CsvTable table;
  table.file = file;
  std::size_t pos = 0;
  std::size_t line_no = 0;
  static const std::regex header_field(R"(^([A-Za-z0-9_]+) \[([^\[\],]+)\]$)");
  auto fail = [&](const std::string& why) {
    throw ReportError(file.string() + ":" + std::to_string(line_no) + ": " + why);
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
  if (line_no == 0) throw ReportError(file.string() + ": empty file (no header)");
  return table;
}

}  // namespace reports
