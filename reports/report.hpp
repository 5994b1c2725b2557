#pragma once
// Entry point of the reports: the HTML report of a finished (or partly failed) study, built from
// the study's output files only (docs/results.md; docs/reports.md describes every page).
//
//   <study_dir>/report/index.html    the study summary
//   <study_dir>/report/<case>.html   one page per case (a failed case: a page saying why)
//   <study_dir>/report/img/*.png     the figures
//
// Every file is written atomically (temporary + rename). Throws ReportError naming the file when
// an input is missing or malformed.
#include <filesystem>

#include "reports/error.hpp"

namespace reports {

struct ReportStats {
  int pages = 0;
  int images = 0;
  double seconds = 0;  // wall time of write_report
};

ReportStats write_report(const std::filesystem::path& study_dir);

}  // namespace reports
