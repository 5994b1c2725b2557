#pragma once
// Typed exceptions of the engine. The engine never aborts the process or prints and goes on:
// every failure is one of these, with a message that names the offending parameter or event.
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace engine {

// Base of every engine error.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A parameter or an input (mesh file, boundary tag, ...) is invalid. The message has the form
// "<parameter> = <value>: <what is wrong>".
class InvalidInput : public Error {
 public:
  InvalidInput(const std::string& parameter, const std::string& value, const std::string& reason)
      : Error(parameter + " = " + value + ": " + reason), parameter_(parameter), value_(value), reason_(reason) {}
  const std::string& parameter() const { return parameter_; }
  const std::string& value() const { return value_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string parameter_, value_, reason_;
};

// A mesh file cannot be read or a mesh is not valid (names the file/line or the entity).
class MeshError : public Error {
 public:
  using Error::Error;
};

// The sparse direct solver failed (singular matrix, out of memory).
class LinearSolverError : public Error {
 public:
  using Error::Error;
};

// A time step produced NaN/Inf or a blow-up: names the time, the step and what exploded.
class Divergence : public Error {
 public:
  Divergence(double time, long step, const std::string& what)
      : Error(describe(time, step, what)), time_(time), step_(step) {}
  double time() const { return time_; }
  long step() const { return step_; }

 private:
  static std::string describe(double time, long step, const std::string& what) {
    std::ostringstream os;
    os.precision(6);
    os << "divergence at t = " << time << " (step " << step << "): " << what;
    return os.str();
  }
  double time_;
  long step_;
};

// The fluid–structure coupling iterations of a step did not converge: names the time, the
// tolerances and the residual history |r_0|, |r_1|, ... (SPEC: coupling acceleration).
class CouplingError : public Error {
 public:
  CouplingError(double time, std::vector<double> residual_history, double relative_tolerance,
                double absolute_tolerance)
      : Error(describe(time, residual_history, relative_tolerance, absolute_tolerance)),
        time_(time),
        residual_history_(std::move(residual_history)) {}
  double time() const { return time_; }
  const std::vector<double>& residual_history() const { return residual_history_; }

 private:
  static std::string describe(double time, const std::vector<double>& history, double relative_tolerance,
                              double absolute_tolerance) {
    std::ostringstream os;
    os.precision(6);
    os << "coupling did not converge at t = " << time << " in " << history.size()
       << " iterations (test |r| <= " << relative_tolerance << " |omega| + " << absolute_tolerance
       << "); residuals:";
    os.precision(3);
    for (const double residual : history) os << ' ' << residual;
    return os.str();
  }
  double time_;
  std::vector<double> residual_history_;
};

// Formats a double for error messages with enough digits to be recognised.
inline std::string to_text(double value) {
  std::ostringstream os;
  os.precision(10);
  os << value;
  return os.str();
}

// Throws InvalidInput unless `condition` holds.
inline void require(bool condition, const std::string& parameter, double value,
                    const std::string& reason) {
  if (!condition) throw InvalidInput(parameter, to_text(value), reason);
}

}  // namespace engine
