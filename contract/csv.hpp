#pragma once
// The project's CSV format (docs/results.md "CSV"): one header line "name [unit],name [unit],..."
// then one record per line, numbers in the shortest form that reads back exactly
// (std::to_chars: "0.1", "-0", "1e-300"), "nan", "inf", "-inf" for non-finite values, lines
// ending with "\n". The writer streams records to "<file>.partial" and gives the file its final
// name at commit(), so a reader never trusts an unfinished file; a killed run's .partial can be
// resumed after a given record. Every failure throws contract::Error naming the file.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace contract {

struct CsvColumn {
  std::string name;  // identifier-like: letters, digits, '_'
  std::string unit;  // e.g. "s", "dyn/cm^2", "1" for dimensionless; non-empty, no , [ ] " or line break
};

// create: a new file (an existing "<file>.partial" is replaced). resume: continue the file of a
// killed run after a restart (see the constructor); resume_sparse: the same for a file that
// records only some steps (no record at the restart step is required).
enum class CsvMode { create, resume, resume_sparse };

class CsvWriter {
 public:
  // create: writes the header to "<file>.partial". Throws for no columns, a bad or repeated name
  // or a bad unit.
  // resume: reopens "<file>.partial" of a killed run restarted after the record whose first
  // value is `resume_after` (the step of its checkpoint): keeps the header, which must equal this
  // writer's, and the records whose first value is <= resume_after, drops the later records and a
  // torn last line, and appends after them; the finished file is then byte-identical to an
  // uninterrupted run's. Throws if the .partial is missing, its header differs, a first value is
  // not a number, or it has no record at resume_after.
  CsvWriter(std::filesystem::path file, std::vector<CsvColumn> columns, CsvMode mode = CsvMode::create,
            double resume_after = 0.0);
  ~CsvWriter();  // leaves the .partial file in place if commit() was not called
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Throws if the row does not have one value per column. Each record is flushed to the
  // operating system as it is appended, so a killed process leaves every appended record in the
  // .partial file (what a resume needs).
  void append(std::span<const double> row);
  // Flushes and renames "<file>.partial" to "<file>". Further appends (or commits) throw.
  void commit();
  const std::vector<CsvColumn>& columns() const { return columns_; }

 private:
  void resume(const std::string& header, double resume_after, bool require_record);
  std::filesystem::path file_;
  std::filesystem::path partial_;
  std::vector<CsvColumn> columns_;
  std::ofstream out_;
  bool committed_ = false;
};

// A CSV file read back into columns.
struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> names;
  std::vector<std::string> units;
  std::vector<std::vector<double>> columns;  // columns[c][row]

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  bool has(std::string_view name) const;
  // The column called `name`; throws naming the file and the column when absent.
  const std::vector<double>& column(std::string_view name) const;
  const std::string& unit(std::string_view name) const;
};

// Throws naming the file (and line) when it is missing or malformed: a bad header field, a
// record with the wrong number of values, a value that is not a number.
CsvTable read_csv(const std::filesystem::path& file);

}  // namespace contract
