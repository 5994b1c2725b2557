#pragma once
// Where the study samples the flow for the indices (SPEC §4): the ventricle V, the aorta A and
// their shifts by ± a quarter leaflet length (how much an index moves with its section), the
// valve section at the hinge, and the vena-contracta candidates every `sections.spacing` from
// the open leaflet's tip to the outlet. A pure function of the configuration, so the recorder
// (during the run) and the indices (afterwards, from the files) agree on it.
#include <vector>

#include "study/case_config.hpp"

namespace study {

struct SectionPlan {
  std::vector<double> x;   // abscissae, sorted, unique [cm]
  int ventricle = 0, aorta = 0, valve = 0;
  int ventricle_minus = 0, ventricle_plus = 0, aorta_minus = 0, aorta_plus = 0;
  int doppler = -1;         // the protocol's Doppler sample volume; -1: at the vena contracta
  std::vector<int> candidates;  // vena-contracta candidates downstream of the open tip
  double shift = 0.0;       // the quarter leaflet length [cm]
  double open_tip_x = 0.0;  // abscissa of the tip at the most open angle [cm]
};

SectionPlan plan_sections(const CaseConfig& config);

// The vena-contracta candidate nearest to x.
int nearest_candidate(const SectionPlan& plan, double x);

// The candidates at or before x (e.g. the aorta section), in the plan's order (increasing x).
std::vector<int> candidates_up_to(const SectionPlan& plan, double x);

// Index of the section at abscissa x (exact match within 1e-12); -1 when absent.
int find_section(const SectionPlan& plan, double x);

}  // namespace study
