#include "study/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/common/errors.hpp"

namespace study {

const std::vector<double>& CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return columns[c];
  throw engine::Error(file.string() + ": no column \"" + name + "\"");
}

namespace {

double parse_number(std::string_view text, const std::filesystem::path& file, std::size_t line) {
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw engine::Error(file.string() + ":" + std::to_string(line) + ": not a number: \"" + std::string(text) + "\"");
  return value;
}

}  // namespace

CsvTable read_csv_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw engine::Error(file.string() + ": cannot open");
  CsvTable table;
  table.file = file;
  std::string line;
  if (!std::getline(in, line)) throw engine::Error(file.string() + ": empty file");
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) {
    const auto bracket = cell.find(" [");
    table.names.push_back(cell.substr(0, bracket));
  }
  table.columns.resize(table.names.size());
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::size_t c = 0, start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::string_view cell(line.data() + start, (comma == std::string::npos ? line.size() : comma) - start);
      if (c >= table.columns.size())
        throw engine::Error(file.string() + ":" + std::to_string(number) + ": more values than columns");
      table.columns[c++].push_back(parse_number(cell, file, number));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (c != table.columns.size())
      throw engine::Error(file.string() + ":" + std::to_string(number) + ": fewer values than columns");
  }
  return table;
}

}  // namespace study
