#pragma once
// The one place where a study case meets the engine: a resolved CaseConfig (protocol units and
// names) becomes an engine::CaseInput (engine aggregates), and the engine's parameter names in
// its errors become protocol paths again.
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/bodyfitted/body_fitted.hpp"
#include "engine/common/errors.hpp"
#include "engine/run/case_input.hpp"
#include "study/case_config.hpp"

namespace study {

// The engine input of a case writing its files into `folder` (empty: none). Throws
// engine::InvalidInput for a value the engine's components refuse (e.g. the pulse phases).
engine::CaseInput to_case_input(const CaseConfig& config, const std::filesystem::path& folder);
// The body-fitted reference of a fixed-leaflet case (reference.body_fitted): steady, or transient
// from rest to t_end (the embedded run's end) at the case's dt and time scheme, the SPEC's
// semi-implicit step.
// Throws std::invalid_argument for a transient case without t_end > 0.
engine::bodyfitted::BodyFittedCase to_body_fitted_case(const CaseConfig& config, double t_end = 0.0);

// The protocol path of an engine parameter name ("valve.fixed_theta_deg" -> "valve.fixed_deg");
// "" when it has none.
std::string protocol_path(std::string_view engine_parameter);
// The engine's refusal with the protocol path in place of the engine's parameter name.
std::string protocol_message(const engine::InvalidInput& error);

// The period of the inlet (the pulse's t4; the whole run for a constant inlet) [s].
double inlet_period(const CaseConfig& config);

}  // namespace study
