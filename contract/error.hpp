#pragma once
// The one exception of the results contract: a results file cannot be written or read, or it
// does not follow the contract (docs/results.md). The message names the file and, for a
// malformed file, the line.
#include <stdexcept>

namespace contract {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace contract
