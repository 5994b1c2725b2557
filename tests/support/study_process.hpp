#pragma once
// The `study` command run as a separate process, as a user or a batch system runs it: started,
// signalled and waited for with a deadline, its output in a log file. For the tests of
// interruptions, concurrent studies and hostile environments (docs/robustness.md).
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

namespace test_support {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A small study of three graded cases at h = 1/16, one 0.1 s pulse (100 steps, checkpoints every
// 23 steps): a few seconds per case, with checkpoints to resume from and queued cases at -j 1.
inline nlohmann::json small_study_protocol() {
  return nlohmann::json::parse(R"({
    "name": "robust",
    "base": {"mesh": {"h": 0.0625},
             "inlet": {"kind": "paper_pulse", "t1": 0.04, "t2": 0.05, "t3": 0.09, "t4": 0.1},
             "time": {"dt": 0.001, "cycles": 1}, "output": {"checkpoint_every": 23}},
    "cases": [{"name": "g1", "grade": 1, "valve": {"block_deg": 80}},
              {"name": "g2", "grade": 2, "valve": {"block_deg": 84}},
              {"name": "g3", "grade": 3, "valve": {"block_deg": 88}}],
    "checks": [{"quantity": "dissipation_cycle", "expected": "decreasing", "tie_tolerance": 0}]
  })");
}

inline fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("avs_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  return p;
}

inline std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class StudyProcess {
 public:
  // `study <arguments...>`, stdout and stderr to `log`; with `prefix` (e.g. {"unshare", "-m", ...})
  // the command is run through it.
  StudyProcess(const std::vector<std::string>& arguments, fs::path log, const std::vector<std::string>& prefix = {})
      : log_(std::move(log)) {
    std::vector<std::string> argv = prefix;
    if (prefix.empty()) argv.push_back(AVS_STUDY_EXE);
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    std::ofstream(log_, std::ios::trunc).flush();  // not an earlier run's log while this one starts
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      std::vector<char*> raw;
      for (auto& a : argv) raw.push_back(a.data());
      raw.push_back(nullptr);
      execvp(raw[0], raw.data());
      _exit(127);
    }
  }
  ~StudyProcess() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  void signal(int sig) const { kill(pid_, sig); }
  // The exit code, -signal when killed, or -1000 when still running at the deadline (then killed).
  int wait(double seconds) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        done_ = true;
        return -1000;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    done_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  std::string output() const { return read_text(log_); }
  // The driver's worker processes (its children).
  std::vector<pid_t> workers() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/task/" + std::to_string(pid_) + "/children");
    std::vector<pid_t> pids;
    for (pid_t p; in >> p;) pids.push_back(p);
    return pids;
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
  bool done_ = false;
};

inline bool wait_until(const std::function<bool()>& condition, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  while (!condition()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Whether no process holds the study folder's lock.
inline bool lock_is_free(const fs::path& folder) {
  const int fd = open((folder / ".study.lock").c_str(), O_RDWR);
  if (fd < 0) return true;
  const bool free = flock(fd, LOCK_EX | LOCK_NB) == 0;
  close(fd);
  return free;
}

// summary.json without what legitimately differs between runs: the wall times.
inline nlohmann::json summary_numbers(const fs::path& folder) {
  nlohmann::json s = nlohmann::json::parse(read_text(folder / "summary.json"));
  s.erase("run");
  for (auto& c : s.at("cases")) c.erase("runtime_s");
  return s;
}

}  // namespace test_support
