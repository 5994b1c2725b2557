#pragma once
// The names of every per-case quantity the study reports (indices.json, summary.json/csv) and
// that a protocol's `checks` may rank. One list, kept with the reader of the result files
// (reports/quantities.hpp: key, unit, clinical unit, label, table group; header-only, no
// OpenCV), so that the protocol reader, the summary and the reports cannot disagree.
// docs/results.md gives each one's definition and unit.
#include "reports/quantities.hpp"

namespace study {

using reports::find_quantity;
using reports::kQuantities;
using reports::QuantityInfo;

}  // namespace study
