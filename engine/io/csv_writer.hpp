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

// create: a new series (an existing "<file>.partial" is replaced). resume: continue the series
// of a killed run after a restart (see the constructor); resume_sparse: the same for a series
// that records only some steps (no record at the restart step is required).
enum class CsvMode { create, resume, resume_sparse };

class CsvWriter {
 public:
  // create: writes the header to "<file>.partial". Throws InvalidInput for no columns, a bad or
  // repeated name or a bad unit.
  // resume: reopens "<file>.partial" of a killed run restarted after the record whose first
  // value is `resume_after` (the step of its checkpoint): keeps the header, which must equal this
  // writer's, and the records whose first value is <= resume_after, drops the later records and a
  // torn last line, and appends after them; the finished file is then byte-identical to an
  // uninterrupted run's. Throws engine::Error naming the file if the .partial is missing, its
  // header differs, a first value is not a number, or it has no record at resume_after.
  CsvWriter(std::filesystem::path file, std::vector<CsvColumn> columns, CsvMode mode = CsvMode::create,
            double resume_after = 0.0);
  ~CsvWriter();  // leaves the .partial file in place if commit() was not called
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Throws InvalidInput if the row does not have one value per column. Each record is flushed
  // to the operating system as it is appended, so a killed process leaves every appended record
  // in the .partial file (what a resume needs).
  void append(std::span<const double> row);
  // Flushes and renames "<file>.partial" to "<file>". Further appends (or commits) throw Error.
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

}  // namespace engine
