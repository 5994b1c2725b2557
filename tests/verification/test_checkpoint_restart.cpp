// Checkpoint / restart through the engine's entry point (engine::run with resume_from): a run
// killed after its checkpoint of step k and restarted from it produces the same files, byte for
// byte, as the uninterrupted run — the series, the snapshots and their .pvd, the later
// checkpoints and the observers' own state (here an accumulator). k is
// chosen not to be a refactorisation step (k = 37: neither 1 mod 10 nor a multiple of 10), so the
// restart relies on the refresh the checkpoint writer requests, not on the schedule. The "kill"
// is an observer that throws a few steps after the checkpoint: every object is destroyed, the
// series stays an uncommitted .partial holding rows past k, which the resume must drop.
// Corrupted, truncated and foreign checkpoints are refused with a message naming the file.
#include <gtest/gtest.h>

#include <functional>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "engine/fluid/pressure_pulse.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/channel_flow.hpp"
#include "engine/run/checkpoint.hpp"
#include "engine/run/fsi_solver.hpp"
#include "engine/run/run.hpp"
#include "engine/run/series_writer.hpp"
#include "engine/structure/rigid_leaflet.hpp"
#include "support/protocol_time_defaults.hpp"

using namespace engine;
namespace fs = std::filesystem;

namespace {

constexpr long restart_step = 37;  // the checkpoint cadence too: checkpoints at 37, 74, 111, ...
constexpr long kill_step = 42;     // the process "dies" after this step (rows 38..42 are lost work)
// The valve run is killed twice: after 42 (restart from 37, the leaflet opening, free) and after
// 225 (restart from 222, the leaflet resting on its 45° stop since about step 200: the contact
// state and its interval must come back too).
constexpr long second_restart_step = 222, second_kill_step = 225;

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in.good()) << file;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

class Folder {
 public:
  explicit Folder(const std::string& name)
      : path_(fs::temp_directory_path() / ("avs_ckpt_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Folder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct SimulatedKill {};

// Throws after step `at` (0: never): the run stops as if killed (observers see RunEnd::aborted,
// so nothing is committed), and the test destroys every object.
class Killer : public Observer {
 public:
  explicit Killer(long at) : at_(at) {}
  void on_step(const StepView& step) override {
    if (step.record.step == at_) throw SimulatedKill{};
  }

 private:
  long at_;
};

// An observer's own accumulators (what the study keeps across steps): the integrated viscous
// dissipation and inlet work, carried through the checkpoint as the observer's saved state.
class Accumulator : public Observer {
 public:
  explicit Accumulator(double dt) : dt_(dt) {}
  void on_step(const StepView& step) override {
    viscous += dt_ * step.record.P_visc;
    inlet += dt_ * step.record.P_in;
  }
  std::vector<double> saved_state() const override { return {viscous, inlet}; }
  void restore_state(std::span<const double> v) override {
    ASSERT_EQ(v.size(), 2u);
    viscous = v[0];
    inlet = v[1];
  }
  std::vector<double> values() const { return {viscous, inlet}; }
  double viscous = 0, inlet = 0;

 private:
  double dt_;
};

// Records θ and the contact flag, to state what the compared window covers.
class LeafletWatch : public Observer {
 public:
  void on_step(const StepView& step) override {
    theta_min = std::min(theta_min, step.record.theta);
    theta_max = std::max(theta_max, step.record.theta);
    if (step.record.contact == static_cast<int>(Contact::block_stop)) ++steps_at_block;
    monolithic_prepares += step.record.work.monolithic_prepares;
    factorisations += step.record.work.factorisations;
  }
  double theta_min = 1e300, theta_max = -1e300;
  long steps_at_block = 0, monolithic_prepares = 0, factorisations = 0;
};

// ---------------------------------------------------------------- the valve (paper Test 1)

// Objects built by hand, for the checkpoint functions tested below the entry point.
struct ValveCase {
  explicit ValveCase(double block_deg = 45.0, bool refactorise_every_step = true) {
    ChannelMeshParams mp;
    mp.h = 1.0 / 16;
    mesh = make_half_channel(mp);
    ChannelBoundaryOptions bc;
    bc.inlet_pressure = pulse;
    fluid = std::make_unique<FluidSolver>(mesh, FluidParams{}, channel_boundaries(bc));
    RigidLeafletParams lp;
    lp.block_deg = block_deg;
    leaflet = std::make_unique<RigidLeaflet>(lp);
    FsiParams fp;
    fp.refactorise_every_step = refactorise_every_step;
    fsi = std::make_unique<FsiSolver>(*fluid, *leaflet, fp);
  }
  Mesh mesh;
  PaperPulse pulse;
  std::unique_ptr<FluidSolver> fluid;
  std::unique_ptr<RigidLeaflet> leaflet;
  std::unique_ptr<FsiSolver> fsi;
};

long valve_steps() {
  if (const char* s = std::getenv("AVS_CHECKPOINT_TEST_STEPS")) return std::atol(s);
  return 240;
}

// Paper Test 1 case 3 at h = 1/16 writing into `folder`, checkpoints every restart_step steps.
CaseInput valve_input(const fs::path& folder, long steps, bool refactorise_every_step) {
  CaseInput in;
  in.mesh.h = 1.0 / 16;
  in.boundaries.inlet_pressure = PaperPulse{};
  RigidLeafletParams lp;
  lp.block_deg = 45.0;
  in.structure = lp;
  in.coupling.refactorise_every_step = refactorise_every_step;
  in.time.grid.dt = 1e-3;
  in.time.grid.steps = steps;
  for (const double t : {0.02, 0.06, 0.21})
    if (t < in.time.grid.time(steps)) in.output.snapshot_times.push_back(t);
  in.output.snapshot_times.push_back(in.time.grid.time(steps));
  in.output.folder = folder;
  in.output.checkpoint_every = restart_step;
  return in;
}

struct RunResult {
  double seconds = 0;
  RunSummary summary;
  std::vector<double> accumulated;
  double theta_min = 0, theta_max = 0;
  long steps_at_block = 0, monolithic_prepares = 0, factorisations = 0;  // the steps observed
};

// One run of `input` (fresh, or resumed from its folder's checkpoint), optionally killed.
RunResult run_case(const CaseInput& input, bool resume, long kill_at) {
  const auto start = std::chrono::steady_clock::now();
  Accumulator accumulator(input.time.grid.dt);
  LeafletWatch watch;
  Killer killer(kill_at);
  RunResult r;
  try {
    std::optional<fs::path> from;
    if (resume) from = input.output.folder / "checkpoint.bin";
    r.summary = run(input, {&accumulator, &watch, &killer}, from);
  } catch (const SimulatedKill&) {
  }
  r.accumulated = accumulator.values();
  r.theta_min = watch.theta_min;
  r.theta_max = watch.theta_max;
  r.steps_at_block = watch.steps_at_block;
  r.monolithic_prepares = watch.monolithic_prepares;
  r.factorisations = watch.factorisations;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

// Every file of the uninterrupted run exists, byte-identical, in the restarted run's folder.
void expect_same_files(const fs::path& reference, const fs::path& restarted) {
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(reference)) {
    const fs::path name = entry.path().filename();
    ASSERT_TRUE(fs::exists(restarted / name)) << name;
    EXPECT_TRUE(read_bytes(entry.path()) == read_bytes(restarted / name)) << name << " differs";
    ++compared;
  }
  std::printf("  %d files compared byte for byte\n", compared);
}

TEST(CheckpointRestart, ValveRestartAtANonRefreshStepIsBitIdentical) {
  Folder reference("valve_reference"), restarted("valve_restarted");
  const long steps = valve_steps();
  const RunResult full = run_case(valve_input(reference.path(), steps, true), false, 0);
  ASSERT_TRUE(fs::exists(reference.path() / "series.csv"));

  const CaseInput input = valve_input(restarted.path(), steps, true);
  const RunResult killed = run_case(input, false, kill_step);
  EXPECT_FALSE(fs::exists(restarted.path() / "series.csv"));  // killed: only the .partial
  ASSERT_TRUE(fs::exists(restarted.path() / "series.csv.partial"));
  const auto checkpoint_size = fs::file_size(restarted.path() / "checkpoint.bin");
  const RunResult resumed_killed = run_case(input, true, second_kill_step);
  EXPECT_FALSE(fs::exists(restarted.path() / "series.csv"));
  EXPECT_GT(resumed_killed.steps_at_block, 0);  // killed while at the stop
  const RunResult resumed = run_case(input, true, 0);
  EXPECT_EQ(resumed.summary.first_step, second_restart_step + 1);

  std::printf("valve: N = %ld steps, restarts after steps %ld and %ld (killed after %ld and %ld); theta in "
              "[%.3f, %.3f] deg, %ld steps at the 45 deg stop; checkpoint %ju bytes; %.1f s uninterrupted, "
              "%.1f + %.1f + %.1f s killed, resumed and killed, resumed\n",
              steps, restart_step, second_restart_step, kill_step, second_kill_step, full.theta_min, full.theta_max,
              full.steps_at_block, static_cast<std::uintmax_t>(checkpoint_size), full.seconds, killed.seconds,
              resumed_killed.seconds, resumed.seconds);
  expect_same_files(reference.path(), restarted.path());
  EXPECT_TRUE(read_bytes(reference.path() / "series.csv") == read_bytes(restarted.path() / "series.csv"));
  EXPECT_EQ(full.accumulated, resumed.accumulated);  // exact: the saved state is bit for bit
  EXPECT_EQ(full.summary.checkpoints, steps / restart_step);
  // The window exercises the coupling, not a leaflet at rest: θ moves by tens of degrees.
  EXPECT_EQ(full.theta_min, 45.0);
  EXPECT_GT(full.theta_max, 89.9);
  EXPECT_GT(full.steps_at_block, steps - second_restart_step);  // on the stop at the second restart
}

// FsiParams::refactorise_every_step = false: the augmented system is factorised on the fluid's
// schedule only (steps 1, 11, 21, 31, then 38 after the checkpoint, 41, ...), GMRES on the stale
// factors in between — the restart must keep that schedule and the factors' age.
TEST(CheckpointRestart, ValveWithTheFluidsFactorisationScheduleRestartsBitIdentically) {
  Folder reference("valve_schedule_reference"), restarted("valve_schedule_restarted");
  const long steps = 60;
  const RunResult full = run_case(valve_input(reference.path(), steps, false), false, 0);
  const CaseInput input = valve_input(restarted.path(), steps, false);
  run_case(input, false, kill_step);
  const RunResult resumed = run_case(input, true, 0);
  std::printf("valve, fluid schedule: N = %ld, restart after %ld; theta in [%.3f, %.3f] deg; %.1f s, %.1f s resumed\n",
              steps, restart_step, full.theta_min, full.theta_max, full.seconds, resumed.seconds);
  expect_same_files(reference.path(), restarted.path());
  EXPECT_EQ(full.accumulated, resumed.accumulated);
}

// A valve case of `steps` steps with `configure` applied, killed after `kill` and resumed: every
// file and every accumulated value of the uninterrupted run, bit for bit. Returns the uninterrupted run.
RunResult expect_exact_restart(const char* name, const std::function<void(CaseInput&)>& configure, long steps = 120,
                               long kill = kill_step) {
  Folder reference(std::string(name) + "_reference"), restarted(std::string(name) + "_restarted");
  const auto input_in = [&](const fs::path& folder) {
    CaseInput in = valve_input(folder, steps, true);
    configure(in);
    return in;
  };
  const RunResult full = run_case(input_in(reference.path()), false, 0);
  const CaseInput input = input_in(restarted.path());
  run_case(input, false, kill);
  const RunResult resumed = run_case(input, true, 0);
  std::printf("%s: N = %ld, killed after %ld; theta in [%.3f, %.3f] deg, %ld steps on the stop; %.1f s, %.1f s resumed\n",
              name, steps, kill, full.theta_min, full.theta_max, full.steps_at_block, full.seconds, resumed.seconds);
  expect_same_files(reference.path(), restarted.path());
  EXPECT_EQ(full.accumulated, resumed.accumulated);
  EXPECT_LT(full.theta_min, 80.0);  // the window holds the leaflet's motion, not only its rest
  return full;
}

// The protocols' coupling.scheme (geometry_explicit) with coupling.augmented_solve bordered (their
// default until 2026-12-24; adaptive since, below): the bordered solve keeps its own fluid factorisation and a cache of triangular
// solves, both dropped at a checkpoint like the monolithic factors, so the restart is exact too.
TEST(CheckpointRestart, ValveWithTheBorderedSolveAndTheExplicitSchemeRestartsBitIdentically) {
  expect_exact_restart("valve_bordered", [](CaseInput& in) {
    in.coupling.augmented_solve = AugmentedSolve::bordered;
    in.coupling.scheme = CouplingScheme::geometry_explicit;
  });
}

// The protocols' default solve, adaptive (bordered while the leaflet moves, monolithic while it
// rests): it decides by the last placement's points, which the checkpoint's refresh forgets in the
// run going on and in the restarted one alike. Killed on the 45° stop (the checkpoint at step 222
// at rest, the opening before it bordered), so both solves and a switch run on each side of the
// restart.
TEST(CheckpointRestart, ValveWithTheAdaptiveSolveRestartsBitIdenticallyOnTheStop) {
  const RunResult full = expect_exact_restart(
      "valve_adaptive",
      [](CaseInput& in) {
        in.coupling.augmented_solve = AugmentedSolve::adaptive;
        in.coupling.scheme = CouplingScheme::geometry_explicit;
      },
      240, second_kill_step);
  EXPECT_GT(full.steps_at_block, 240 - second_restart_step);  // at rest from before the checkpoint on
  EXPECT_GT(full.monolithic_prepares, 240 - second_restart_step);  // and solved monolithic there
  EXPECT_LT(full.monolithic_prepares, full.steps_at_block + 2);   // and only there
}

// A protocol's time defaults: BDF2 for fluid and leaflet (time.integrator bdf2), the steady SUPG
// τ. The checkpoint carries u^{n-1}, ω^{n-1}, θ^{n-1} and the last dt, so the restarted step is a
// BDF2 step with the same history.
TEST(CheckpointRestart, ValveWithTheBdf2FluidRestartsBitIdentically) {
  const test_support::ProtocolTimeDefaults defaults = test_support::protocol_time_defaults();
  ASSERT_EQ(defaults.scheme, TimeScheme::bdf2);
  expect_exact_restart("valve_bdf2", [&](CaseInput& in) {
    in.fluid.time_scheme = in.structure->time_scheme = defaults.scheme;
    in.fluid.supg_time_scale = defaults.supg_time_scale;
    in.coupling.augmented_solve = AugmentedSolve::bordered;
    in.coupling.scheme = CouplingScheme::geometry_explicit;
  });
}

// The projected pressure stabilisation: its projection is rebuilt from the checkpointed pressure
// and the cut of the checkpointed leaflet, so the restarted step sees the same xi.
TEST(CheckpointRestart, ValveWithTheProjectedPressureStabilisationRestartsBitIdentically) {
  const test_support::ProtocolTimeDefaults defaults = test_support::protocol_time_defaults();
  expect_exact_restart("valve_projected", [&](CaseInput& in) {
    in.fluid.time_scheme = in.structure->time_scheme = defaults.scheme;
    in.fluid.supg_time_scale = defaults.supg_time_scale;
    in.fluid.pressure_stabilisation_form = PressureStabilisationForm::projected;
    in.coupling.augmented_solve = AugmentedSolve::bordered;
    in.coupling.scheme = CouplingScheme::geometry_explicit;
  });
}

// Refactorisation by need (fluid.refactorise_above_iterations): the age of the factorisation and
// the previous step's GMRES count decide, and both restart from the checkpoint's refresh in the
// run that goes on and in the restarted one.
TEST(CheckpointRestart, ValveRefactorisedByNeedRestartsBitIdentically) {
  expect_exact_restart("valve_by_need", [](CaseInput& in) {
    in.coupling.augmented_solve = AugmentedSolve::bordered;
    in.coupling.scheme = CouplingScheme::geometry_explicit;
    in.fluid.linear_solver.refactorisation_interval = 40;
    in.fluid.linear_solver.refactorise_above_iterations = 6;
  });
}

// Refactorisation by cost (fluid.refactorisation_cost, a protocol's default with the adaptive
// solve): the steps on the factorisation and their GMRES iterations decide at rest, and both
// restart from the checkpoint's refresh (whose next step factorises, so the counts start afresh
// in both runs). Killed on the 45° stop, where the rule acts: it factorises more often than the
// step schedule there.
TEST(CheckpointRestart, ValveRefactorisedByCostRestartsBitIdenticallyOnTheStop) {
  const test_support::ProtocolTimeDefaults defaults = test_support::protocol_time_defaults();
  const auto configure = [&](double cost) {
    return [&defaults, cost](CaseInput& in) {
      in.fluid.time_scheme = in.structure->time_scheme = defaults.scheme;
      in.fluid.supg_time_scale = defaults.supg_time_scale;
      in.coupling.augmented_solve = AugmentedSolve::adaptive;
      in.coupling.scheme = CouplingScheme::geometry_explicit;
      in.fluid.linear_solver.refactorisation_cost = cost;
    };
  };
  const RunResult full = expect_exact_restart("valve_by_cost", configure(15), 240, second_kill_step);
  EXPECT_GT(full.monolithic_prepares, 240 - second_restart_step);  // at rest, where the cost decides
  Folder scheduled_folder("valve_by_cost_scheduled");
  CaseInput scheduled = valve_input(scheduled_folder.path(), 240, true);
  configure(0)(scheduled);
  const RunResult on_schedule = run_case(scheduled, false, 0);
  std::printf("by cost: %ld factorisations in 240 steps, on the schedule %ld\n", full.factorisations, on_schedule.factorisations);
  EXPECT_GT(full.factorisations, on_schedule.factorisations);
}

// ---------------------------------------------------------------- the tube without valve

// Objects built by hand, for the checkpoint functions tested below the entry point.
struct TubeCase {
  explicit TubeCase(double h = 1.0 / 16) {
    ChannelMeshParams mp;
    mp.h = h;
    mesh = make_half_channel(mp);
    ChannelBoundaryOptions bc;
    bc.inlet_pressure = pulse;
    FluidParams fp;
    fp.linear_solver.refactorisation_interval = 10;  // LU on steps 1, 11, 21, 31, GMRES in between
    fluid = std::make_unique<FluidSolver>(mesh, fp, channel_boundaries(bc));
  }
  Mesh mesh;
  PaperPulse pulse;
  std::unique_ptr<FluidSolver> fluid;
};

// The channel without structure: a CaseInput without a structure, snapshots of the initial state
// (t = 0) and three later times.
CaseInput tube_input(const fs::path& folder) {
  CaseInput in;
  in.mesh.h = 1.0 / 16;
  in.boundaries.inlet_pressure = PaperPulse{};
  in.fluid.linear_solver.refactorisation_interval = 10;  // LU on steps 1, 11, 21, 31, GMRES in between
  in.time.grid.dt = 1e-3;
  in.time.grid.steps = 120;
  in.output.folder = folder;
  in.output.snapshot_times = {0.0, 0.01, 0.05, in.time.grid.time(120)};
  in.output.checkpoint_every = restart_step;
  return in;
}

TEST(CheckpointRestart, FluidRestartAtANonRefreshStepIsBitIdentical) {
  Folder reference("tube_reference"), restarted("tube_restarted");
  const RunResult full = run_case(tube_input(reference.path()), false, 0);
  const CaseInput input = tube_input(restarted.path());
  const RunResult killed = run_case(input, false, kill_step);
  EXPECT_FALSE(fs::exists(restarted.path() / "series.csv"));
  const auto checkpoint_size = fs::file_size(restarted.path() / "checkpoint.bin");
  const RunResult resumed = run_case(input, true, 0);
  std::printf("tube: N = %ld steps, restart after step %ld; checkpoint %ju bytes; LU factorisations %ld "
              "(uninterrupted), %ld (resumed); %.1f s + %.1f s + %.1f s\n",
              input.time.grid.steps, restart_step, static_cast<std::uintmax_t>(checkpoint_size),
              full.summary.linear_solver.factorisations, resumed.summary.linear_solver.factorisations, full.seconds,
              killed.seconds, resumed.seconds);
  expect_same_files(reference.path(), restarted.path());
  EXPECT_EQ(full.accumulated, resumed.accumulated);
  EXPECT_TRUE(fs::exists(reference.path() / "fields_000000.vtu"));  // the initial state, requested at t = 0
  // Uninterrupted: steps 1, 11, 21, 31, 38 (the refresh after the checkpoint of 37), 41, 51, 61,
  // 71, 75 (after 74), 81, 91, 101, 111, 112 (after 111): 15. GMRES on the stale LU in between.
  EXPECT_EQ(full.summary.linear_solver.factorisations, 15);
  EXPECT_EQ(full.summary.linear_solver.krylov_solves, input.time.grid.steps - 15);
}

// ---------------------------------------------------------------- refused checkpoints

class RefusedCheckpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    TubeCase c;
    for (long n = 1; n <= 3; ++n) c.fluid->step(n * 1e-3, 1e-3);
    const double extra[] = {1.5, -2.0};
    write_checkpoint(file(), *c.fluid, 3, extra);
    bytes_ = read_bytes(file());
  }
  fs::path file() const { return folder_.path() / "checkpoint.bin"; }
  // The message of what read_checkpoint throws into a fresh tube (h = 1/16 unless given).
  std::string refusal(double h = 1.0 / 16) {
    TubeCase c(h);
    try {
      read_checkpoint(file(), *c.fluid);
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  Folder folder_{"refused_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
  std::string bytes_;
};

TEST_F(RefusedCheckpoint, AValidOneRestoresStateStepAndExtra) {
  TubeCase reference;
  for (long n = 1; n <= 3; ++n) reference.fluid->step(n * 1e-3, 1e-3);
  TubeCase c;
  const CheckpointContent content = read_checkpoint(file(), *c.fluid);
  EXPECT_EQ(content.step, 3);
  EXPECT_EQ(content.extra, (std::vector<double>{1.5, -2.0}));
  EXPECT_EQ(c.fluid->steps_taken(), 3);
  EXPECT_EQ(c.fluid->time(), reference.fluid->time());
  EXPECT_TRUE(c.fluid->state() == reference.fluid->state());
  // Layout: 48-byte header + 8 per block + the doubles + 8-byte checksum.
  const std::size_t values = 2 + 3 * static_cast<std::size_t>(c.mesh.num_vertices()) + 2;
  EXPECT_EQ(bytes_.size(), 40 + 2 * 8 + 8 * values + 8);
}

TEST_F(RefusedCheckpoint, AFlippedByteIsAChecksumMismatchNamingTheFile) {
  std::string corrupted = bytes_;
  corrupted[corrupted.size() / 2] ^= 0x10;
  write_bytes(file(), corrupted);
  const std::string message = refusal();
  EXPECT_NE(message.find(file().string()), std::string::npos) << message;
  EXPECT_NE(message.find("checksum mismatch"), std::string::npos) << message;
}

TEST_F(RefusedCheckpoint, ATruncatedFileIsRefused) {
  write_bytes(file(), bytes_.substr(0, bytes_.size() - 100));
  EXPECT_NE(refusal().find("checksum mismatch (the file is corrupted or truncated)"), std::string::npos);
  write_bytes(file(), bytes_.substr(0, 20));
  EXPECT_NE(refusal().find("truncated"), std::string::npos) << refusal();
  write_bytes(file(), "");
  EXPECT_NE(refusal().find("wrong magic"), std::string::npos) << refusal();
}

TEST_F(RefusedCheckpoint, WrongMagicAndVersionAreNamed) {
  std::string other = bytes_;
  other[0] = 'X';
  write_bytes(file(), other);
  EXPECT_NE(refusal().find("wrong magic"), std::string::npos) << refusal();
  other = bytes_;
  other[8] = 7;  // format version 7
  write_bytes(file(), other);
  EXPECT_NE(refusal().find("format version 7, this engine reads version 1"), std::string::npos) << refusal();
}

TEST_F(RefusedCheckpoint, AMissingFileIsNamed) {
  fs::remove(file());
  const std::string message = refusal();
  EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
  EXPECT_NE(message.find(file().string()), std::string::npos) << message;
}

TEST_F(RefusedCheckpoint, AnotherMeshIsRefused) {
  const std::string message = refusal(1.0 / 8);
  EXPECT_NE(message.find("another mesh"), std::string::npos) << message;
  EXPECT_NE(message.find(file().string()), std::string::npos) << message;
}

TEST_F(RefusedCheckpoint, AFluidOnlyCheckpointIsNotAValveOne) {
  ValveCase c;
  try {
    read_checkpoint(file(), *c.fsi);
    FAIL() << "accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("a fluid-only checkpoint, but this is a valve (FSI) run"), std::string::npos)
        << e.what();
  }
}

TEST_F(RefusedCheckpoint, AnotherValveIsRefused) {
  ValveCase written;
  written.fsi->step(1e-3, 1e-3);
  write_checkpoint(file(), *written.fsi, 1);
  ValveCase other(20.0);  // θ_block = 20° instead of 45°
  try {
    read_checkpoint(file(), *other.fsi);
    FAIL() << "accepted";
  } catch (const CheckpointError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("does not match this run"), std::string::npos) << message;
    EXPECT_NE(message.find("valve.block_deg"), std::string::npos) << message;
    EXPECT_NE(message.find(file().string()), std::string::npos) << message;
  }
  ValveCase same;
  EXPECT_EQ(read_checkpoint(file(), *same.fsi).step, 1);
  EXPECT_EQ(RigidLeaflet::theta(same.leaflet->state()), RigidLeaflet::theta(written.leaflet->state()));
  EXPECT_TRUE(same.fluid->state() == written.fluid->state());
}

}  // namespace

namespace {

// A checkpoint of another time grid, or beyond the run's last step, is refused; a resumed series
// refuses to continue at another step than the one after its checkpoint.
TEST_F(RefusedCheckpoint, ARestartMustContinueAtTheStepAfterTheCheckpoint) {
  CaseInput input;
  input.mesh.h = 1.0 / 16;
  input.boundaries.inlet_pressure = PaperPulse{};
  input.fluid.linear_solver.refactorisation_interval = 10;
  input.time.grid.steps = 10;
  input.time.grid.dt = 2e-3;  // the checkpoint's run had dt = 1e-3
  try {
    run(input, {}, file());
    FAIL() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("solver time at restart"), std::string::npos) << e.what();
  }
  input.time.grid.dt = 1e-3;
  input.time.grid.steps = 2;  // the checkpoint is of step 3
  EXPECT_THROW(run(input, {}, file()), CheckpointError);

  TubeCase c;
  const fs::path series = folder_.path() / "series.csv";
  {
    SeriesWriter fresh(series);
    fresh.on_start(RunStart{c.mesh, TimeGrid{0.0, 1e-3, 10}, 1, false, *c.fluid, nullptr});
    for (long n = 1; n <= 3; ++n) {
      StepRecord r;
      r.step = n;
      fresh.on_step(StepView{r, *c.fluid, nullptr});
    }
  }
  SeriesWriter resumed(series);
  resumed.on_start(RunStart{c.mesh, TimeGrid{0.0, 1e-3, 10}, 4, true, *c.fluid, nullptr});
  StepRecord r;
  r.step = 5;
  EXPECT_THROW(resumed.on_step(StepView{r, *c.fluid, nullptr}), InvalidInput);
}

}  // namespace
