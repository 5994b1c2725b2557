#pragma once
// The clinical indices and the true quantities of one case (SPEC §4), from its files
// (sections.csv, series.csv) as the study wrote them: the section waveforms of the last cycle go
// to the `indices` library as plain arrays. Every definition is a documented default
// (docs/results.md "indices.json"): the vena contracta is the argmin of the true jet area at the
// step of peak valve flow, then held fixed over the cycle like a Doppler beam; V_VC is the
// section maximum of u_x there, V_V and VTI_V the ventricle section's maximum.
#include <nlohmann/json.hpp>

#include "study/case_config.hpp"
#include "contract/csv.hpp"
#include "study/section_plan.hpp"

namespace study {

// The full-channel width of the section at x [cm] (twice the wall height of the geometry).
double section_width(const CaseConfig& config, double x);

// indices.json without the "case"/"grade" keys (the caller adds them), for the cycle that ends at
// t_end (the run's last time: a periodicity stop may end it before time.t_end); rows of the files
// outside that cycle are ignored. Throws std::runtime_error when the cycle has no forward flow
// through the valve (no ejection: the indices are undefined).
nlohmann::json compute_indices(const CaseConfig& config, const SectionPlan& plan, const contract::CsvTable& sections,
                               const contract::CsvTable& series, double t_end);

// The severity classes (indices.json "severity") of the quantities of an indices.json, A_V the
// ventricle section's width.
nlohmann::json severity_of(const nlohmann::json& quantities, double area_v);

// The indices a periodicity stop compares between consecutive cycles (time.periodicity).
const std::vector<std::string>& periodicity_quantities();
// The largest relative change of those quantities between two indices.json objects (NaN when
// none is finite in both).
double cycle_change(const nlohmann::json& previous, const nlohmann::json& last);

}  // namespace study
