#pragma once
// The one exception of the reports: an input file is missing or malformed, or an output cannot be
// written. It is the results contract's error (contract/error.hpp), the same type the CSV reader
// and the atomic writer throw; the message names the file.
#include "contract/error.hpp"

namespace reports {

using ReportError = contract::Error;

}  // namespace reports
