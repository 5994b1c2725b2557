#pragma once
// The known clinical effects, checked on a sweep (issue "where the indices fail" §3), each where
// the sweep has the factor it needs:
// - pressure recovery: does Doppler − net (catheter downstream) grow as the aorta narrows
//   (Baumgartner et al., JACC 1999)? needs geometry.aorta_height;
// - Gorlin and flow: does the Gorlin area move with the flow at a fixed valve, and by how much
//   against the true jet area? needs inlet.stroke_volume;
// - ELCo: does the energy-loss coefficient order the cases by the truth better than the Doppler
//   area (Kendall's tau-b with el_true) when the aorta size varies (Garcia et al., Circulation
//   2000)? needs geometry.aorta_height.
// Each finding states what it measured; "not applicable" when the factor is not swept.
#include <vector>

#include <nlohmann/json.hpp>

#include "study/protocol.hpp"
#include "study/ranking.hpp"

namespace study {

// summary.json "findings" (docs/results.md).
nlohmann::json findings_json(const Protocol& protocol, const std::vector<CaseValues>& values);

}  // namespace study
