#pragma once
// reference.json (and, for a transient case, reference_series.csv) of reference.body_fitted: the
// fixed-leaflet case solved again on the body-fitted slit mesh (engine/bodyfitted/, P2/P1, reaction
// loads) beside the embedded method's values, and their gaps (docs/results.md).
#include <filesystem>

#include "contract/csv.hpp"
#include "study/case_config.hpp"

namespace study {

// Solves the reference (steady, or transient over the embedded run's time span [0, t_end of
// series]) and writes the files atomically into `folder`. Throws what the reference throws
// (engine errors: its mesh, a divergence, a Newton that does not converge).
void write_reference(const std::filesystem::path& folder, const CaseConfig& config, const contract::CsvTable& series);

}  // namespace study
