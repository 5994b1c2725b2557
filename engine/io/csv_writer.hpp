#pragma once
// Time series as CSV: one header line "name [unit],name [unit],..." then one row per record,
// numbers in the shortest form that reads back exactly (std::to_chars: "0.1", "-0", "1e-300"),
// "nan", "inf", "-inf" for non-finite values; lines end with "\n". Rows are streamed to
// "<file>.partial" and the file takes its final name at commit(), so a reader never trusts an
// unfinished series. Missing parent folders are created. I/O failures throw engine::Error.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace engine {

struct CsvColumn {
  std::string name;  // identifier-like: letters, digits, '_'
  std::string unit;  // e.g. "s", "dyn/cm^2", "1" for dimensionless; non-empty, no , [ ] " or line break
};

class CsvWriter {
 public:
  // Writes the header to "<file>.partial". Throws InvalidInput for no columns, a bad or repeated
  // name or a bad unit.
  CsvWriter(std::filesystem::path file, std::vector<CsvColumn> columns);
  ~CsvWriter();  // leaves the .partial file in place if commit() was not called
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Throws InvalidInput if the row does not have one value per column.
  void append(std::span<const double> row);
  // Flushes and renames "<file>.partial" to "<file>". Further appends (or commits) throw Error.
  void commit();
  const std::vector<CsvColumn>& columns() const { return columns_; }

 private:
  std::filesystem::path file_;
  std::filesystem::path partial_;
  std::vector<CsvColumn> columns_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace engine
