#pragma once
// The one exception of the reports: an input file is missing or malformed, or an output cannot be
// written. The message names the file.
#include <stdexcept>
#include <string>

namespace reports {

class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace reports
