#pragma once
// Reads a numeric CSV file of the project's format (header "name [unit],...", numbers, "nan",
// "inf") back into columns: the study computes the indices from the files it wrote, the same
// data a reader of the results sees.
#include <filesystem>
#include <string>
#include <vector>

namespace study {

struct CsvTable {
  std::vector<std::string> names;             // without the units
  std::vector<std::vector<double>> columns;   // columns[c][row]
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  // The column called `name`; throws engine::Error naming the file's column when absent.
  const std::vector<double>& column(const std::string& name) const;
  std::filesystem::path file;
};

// Throws engine::Error naming the file (and line) when it cannot be read or parsed.
CsvTable read_csv_table(const std::filesystem::path& file);

}  // namespace study
