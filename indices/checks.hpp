#pragma once
// Argument checks shared by the indices sources (internal; not part of the public API). Every
// failure throws std::invalid_argument with "function: argument = value: reason".
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace indices::checks {

[[noreturn]] inline void fail(std::string_view function, std::string_view argument, double value,
                              std::string_view reason) {
  std::ostringstream message;
  message.precision(12);
  message << function << ": " << argument << " = " << value << ": " << reason;
  throw std::invalid_argument(message.str());
}

// "name[i]" (built with append: GCC 12 flags a false -Wrestrict on "[" + std::to_string(i)).
inline std::string indexed(std::string_view name, std::size_t i) {
  std::string result(name);
  result += '[';
  result += std::to_string(i);
  result += ']';
  return result;
}

// Every value finite, else fail naming "name[i]".
template <class Values>
void require_all_finite(std::string_view function, std::string_view name, const Values& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) fail(function, indexed(name, i), values[i], "must be finite");
  }
}

// Strictly increasing values, else fail naming "name[i]".
template <class Values>
void require_increasing(std::string_view function, std::string_view name, const Values& values) {
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (!(values[i] > values[i - 1])) {
      fail(function, indexed(name, i), values[i],
           "samples must be strictly increasing (previous " + std::to_string(values[i - 1]) + ")");
    }
  }
}

inline void require_finite(std::string_view function, std::string_view argument, double value) {
  if (!std::isfinite(value)) fail(function, argument, value, "must be finite");
}

inline void require_positive(std::string_view function, std::string_view argument, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) fail(function, argument, value, "must be positive and finite");
}

inline void require_non_negative(std::string_view function, std::string_view argument, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) fail(function, argument, value, "must be non-negative and finite");
}

inline void require_size_at_least(std::string_view function, std::string_view argument, std::size_t size,
                                  std::size_t minimum) {
  if (size < minimum) {
    fail(function, std::string(argument) + ".size()", static_cast<double>(size),
         "needs at least " + std::to_string(minimum) + " samples");
  }
}

inline void require_same_size(std::string_view function, std::string_view argument, std::size_t size,
                              std::string_view reference, std::size_t reference_size) {
  if (size != reference_size) {
    fail(function, std::string(argument) + ".size()", static_cast<double>(size),
         "must equal " + std::string(reference) + ".size() = " + std::to_string(reference_size));
  }
}

}  // namespace indices::checks
