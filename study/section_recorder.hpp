#pragma once
// Samples the sections of the SectionPlan after each step of the last cycle (sections.csv: Q,
// section-mean p, peak u_x, true jet area, mechanical energy flux, all of the full channel), the
// axis at the snapshot steps (axis.csv, the paper's Fig. 6), and keeps the profiles of the step
// of peak valve flow, written as profiles.csv (V, VC, A) at the end. docs/results.md gives the
// columns. The engine's probe gives the arrays; `indices` turns them into section quantities.
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/io/csv_writer.hpp"
#include "engine/probes/line_probe.hpp"
#include "study/case_config.hpp"
#include "study/section_plan.hpp"

namespace study {

// The quantities of one section at one time (full channel).
struct SectionMeasure {
  double flow_rate = 0;    // [cm^2/s]
  double mean_pressure = 0;  // [dyn/cm^2]
  double peak_velocity = 0;  // max u_x [cm/s]
  double jet_area = 0;     // [cm]
  double energy_flux = 0;  // [erg/(s cm)]
};

// The vena contracta among the plan's candidates up to the aorta: argmin of the jet area
// (candidates without forward flow are skipped); -1 when none has forward flow.
int vena_contracta(const SectionPlan& plan, std::span<const double> jet_areas, double aorta_x);

class SectionRecorder {
 public:
  // Records the steps n >= first_step (and axis.csv at axis_steps). resume_step > 0: continue the
  // .partial files of a run interrupted after that step (rows of later steps are dropped).
  SectionRecorder(const std::filesystem::path& folder, const engine::Mesh& mesh, const CaseConfig& config,
                  SectionPlan plan, long first_step, std::vector<long> axis_steps, long resume_step = 0);
  // After step n; `time` overrides the fluid's time (a steady state recorded as t = 0 and 1).
  void record(const engine::FluidSolver& fluid, long n, std::optional<double> time = {});
  // completed: writes profiles.csv and commits the CSV files.
  void finish(bool completed);

  // The running peak (what a restart needs besides the files): flat doubles for a checkpoint.
  std::vector<double> save() const;
  void restore(std::span<const double> saved);

 private:
  SectionMeasure measure(const Eigen::VectorXd& state, int section, bool keep_profile);
  void write_profiles() const;

  std::filesystem::path folder_;
  const engine::Mesh& mesh_;
  CaseConfig config_;
  SectionPlan plan_;
  long first_step_;
  std::vector<long> axis_steps_;
  engine::FieldProbe probe_;
  std::unique_ptr<engine::CsvWriter> sections_, axis_;
  // The step of peak valve flow so far: its time, flow, jet areas and profiles (half channel).
  double peak_flow_ = -1e300, peak_time_ = 0;
  std::vector<double> peak_jet_areas_;
  std::vector<engine::SectionSample> peak_profiles_, current_profiles_;
};

}  // namespace study
