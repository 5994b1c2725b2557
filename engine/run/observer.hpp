#pragma once
// What a run tells the world: after each step one StepRecord (contract/records.hpp) and a read-only
// view of the state it describes. Every output is an observer (the series, the snapshots, the
// checkpoints, the study's sections and progress); the run owns none of them.
#include <span>
#include <vector>

#include "engine/fluid/fluid_solver.hpp"
#include "engine/mesh/mesh.hpp"
#include "engine/run/time_loop.hpp"
#include "contract/records.hpp"

namespace engine {

using StepRecord = contract::StepRecord;

// The embedded surface of the step: the polyline (an open leaflet starts at its hinge, which
// carries no multiplier point, so its multiplier is zero) and the multipliers [dyn/cm].
struct SurfaceView {
  std::vector<Point> points;
  std::vector<double> multipliers;  // 2 per point (x, y)
  bool closed = false;
};

struct StepView {
  const StepRecord& record;
  const FluidSolver& fluid;     // the state after the step (fields, mesh, energy budget)
  const SurfaceView* surface;   // null without a structure
};

struct RunStart {
  const Mesh& mesh;
  TimeGrid grid;                // steady runs: t0 = 0, dt = 1, steps = 1
  long first_step = 1;          // the first step to be reported (steady: 0; resumed: k + 1)
  bool resumed = false;         // restarted from the checkpoint of step first_step - 1
  const FluidSolver& fluid;     // the initial (or restored) state
  const SurfaceView* surface;   // null without a structure
};

enum class RunEnd { completed, aborted };

class Observer {
 public:
  virtual ~Observer() = default;
  // Once before the first step (after a checkpoint's state was restored into the observers).
  virtual void on_start(const RunStart& /*start*/) {}
  virtual void on_step(const StepView& step) = 0;
  // Once at the end; aborted when a step or an observer threw (the exception then propagates).
  virtual void on_end(RunEnd /*end*/) {}
  // True when the run may end after the step just reported (e.g. the flow is periodic): the run
  // then ends, completed, before its grid's last step. Asked after every step.
  virtual bool finished() const { return false; }
  // What the observer must carry across a restart, saved in every checkpoint, and given back by
  // restore_state before on_start of the resumed run (the same observers, in the same order).
  virtual std::vector<double> saved_state() const { return {}; }
  virtual void restore_state(std::span<const double> /*state*/) {}
};

}  // namespace engine
