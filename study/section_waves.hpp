#pragma once
// The section waveforms of one cycle, read back from sections.csv, and the vena-contracta
// waveforms made of them: at an abscissa between two candidate sections (interpolated), or the
// envelope over the candidates. Where the indices read the vena contracta (study/case_indices.cpp).
#include <vector>

#include "contract/csv.hpp"
#include "indices/samples.hpp"
#include "study/section_plan.hpp"

namespace study {

// The waveforms of one section over the steps of a cycle (all sections share the steps).
struct SectionWaves {
  indices::Waveform flow_rate, mean_pressure, peak_velocity, jet_area, energy_flux;
};

// Every section's waveforms over the steps with t in [begin, end] (the other rows belong to other
// cycles). Throws when a row's section is not in the plan or a section has fewer than two samples.
std::vector<SectionWaves> split_sections(const SectionPlan& plan, const contract::CsvTable& table, double begin,
                                         double end);

// The waveforms at abscissa x, linear in x between the two candidates about it (clipped to the
// candidates): with a vena contracta that moves continuously, the indices do too. At a candidate
// (within 1e-6 of the spacing), that section's waveforms exactly.
SectionWaves waves_at(const SectionPlan& plan, const std::vector<SectionWaves>& w, double x);

// At every step, the extremum over the candidate sections up to aorta_x (sections.vena_contracta =
// envelope): the highest peak velocity, the lowest section-mean pressure, the smallest positive
// jet area (0 when no candidate has forward flow). A maximum of continuous waveforms is continuous:
// unlike an argmin, it does not jump between near-equal minima. It has no flow rate or energy flux
// of its own: those are NaN, and no vena-contracta index reads them.
SectionWaves envelope_of(const SectionPlan& plan, const std::vector<SectionWaves>& w, double aorta_x);

}  // namespace study
