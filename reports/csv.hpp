#pragma once
// Reader of the project's CSV series (docs/results.md "CSV: time series"): a header of
// "name [unit]" fields, then numeric records ("nan", "inf", "-inf" allowed). Also reads the
// long-format sections.csv / profiles.csv / axis.csv, which follow the same conventions.
#include <filesystem>
#include <string>
#include <vector>

namespace reports {

struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> names;
  std::vector<std::string> units;
  std::vector<std::vector<double>> columns;  // columns[c][row]

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  bool has(const std::string& name) const;
  // The column called `name`; throws ReportError naming the file and the column when absent.
  const std::vector<double>& column(const std::string& name) const;
  const std::string& unit(const std::string& name) const;
};

// Throws ReportError naming the file (and line) when it is missing or malformed: a bad header
// field, a record with the wrong number of values, a value that is not a number.
CsvTable read_csv(const std::filesystem::path& file);

}  // namespace reports
