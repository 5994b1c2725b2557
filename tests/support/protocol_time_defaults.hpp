#pragma once
// The time scheme a study protocol runs by default, read from the study's schema and its mapping
// onto the engine (study/to_engine.cpp) rather than restated: the engine's own defaults are the
// paper's scheme, a protocol's are whatever the schema says.
#include "engine/run/case_input.hpp"
#include "study/case_config.hpp"
#include "study/to_engine.hpp"

namespace test_support {

struct ProtocolTimeDefaults {
  engine::TimeScheme scheme;  // fluid and leaflet (time.integrator)
  bool supg_time_scale;       // fluid.supg_tau = transient
};

inline ProtocolTimeDefaults protocol_time_defaults() {
  const engine::CaseInput defaults = study::to_case_input(study::default_config(), {});
  return {defaults.fluid.time_scheme, defaults.fluid.supg_time_scale};
}

}  // namespace test_support
