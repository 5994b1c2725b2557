#pragma once
// An observer of the run that samples the sections of the SectionPlan after each step of the
// last cycle (sections.csv: Q, section-mean p, peak u_x, true jet area, mechanical energy flux,
// all of the full channel), the axis at the snapshot steps (axis.csv, the paper's Fig. 6), and
// keeps the profiles of the step of peak valve flow, written as profiles.csv (V, VC, A) at the
// end. The records and columns are contract/records.hpp's. The engine's probe gives the arrays;
// `indices` turns them into section quantities. Sample counts follow the mesh's cell sizes.
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "engine/probes/line_probe.hpp"
#include "engine/run/observer.hpp"
#include "contract/csv.hpp"
#include "study/case_config.hpp"
#include "study/section_plan.hpp"

namespace study {

// The vena contracta's abscissa among the plan's candidates up to the aorta (candidates without
// forward flow are skipped; NaN when none has forward flow): the argmin of the jet area, or with a
// tolerance the centroid of the dip about the argmin (the adjacent candidates with a <= (1 + 5 tol)
// a_min) weighted by exp(-(a - a_min)/(tol a_min)). A flat minimum's argmin jumps from one end to
// the other with a small change of the flow; the centroid moves continuously. Two dips apart,
// beyond a bump higher than 5 tol, stay two minima: the argmin's dip is taken.
double vena_contracta_x(const SectionPlan& plan, std::span<const double> jet_areas, const SectionsConfig& sections);

class SectionRecorder final : public engine::Observer {
 public:
  // Records the steps n >= first_step, and axis.csv at the steps nearest to axis_times.
  // cycle_steps > 0: several cycles are recorded, and profiles.csv is of the last one's peak (the
  // peak search starts again after every cycle_steps).
  SectionRecorder(std::filesystem::path folder, const CaseConfig& config, SectionPlan plan, long first_step,
                  std::vector<double> axis_times, long cycle_steps = 0);
  void on_start(const engine::RunStart& start) override;
  void on_step(const engine::StepView& step) override;
  // Completed: writes profiles.csv and commits the CSV files.
  void on_end(engine::RunEnd end) override;
  // The running peak (what a restart needs besides the files).
  std::vector<double> saved_state() const override;
  void restore_state(std::span<const double> saved) override;

 private:
  struct Measure {
    contract::SectionRecord record;
    engine::SectionSample profile;
  };
  Measure measure(const Eigen::VectorXd& state, int section, long n, double t) const;
  void record_axis(const Eigen::VectorXd& state, long n, double t);
  void write_profiles() const;

  std::filesystem::path folder_;
  CaseConfig config_;
  SectionPlan plan_;
  long first_step_;
  std::vector<double> axis_times_;
  long cycle_steps_;
  std::vector<long> axis_steps_;
  std::unique_ptr<engine::FieldProbe> probe_;
  int samples_ = 0;           // points per section profile (half channel)
  double axis_spacing_ = 0;   // [cm]
  std::unique_ptr<contract::CsvWriter> sections_, axis_;
  // The step of peak valve flow so far: its time, flow, jet areas and profiles (half channel).
  double peak_flow_ = -1e300, peak_time_ = 0;
  std::vector<double> peak_jet_areas_;
  std::vector<engine::SectionSample> peak_profiles_;
};

}  // namespace study
