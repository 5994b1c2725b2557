#pragma once
// JSON files of the study: written atomically (temporary file + rename, contract/atomic_file), read with a
// clear error naming the file.
#include <cmath>
#include <filesystem>
#include <limits>

#include <nlohmann/json.hpp>

namespace study {

// Pretty-printed (2 spaces), keys sorted, a final newline. Non-finite numbers must already be null.
void write_json_atomically(const std::filesystem::path& file, const nlohmann::json& value);
// Throws contract::Error naming the file when it is missing or not valid JSON.
nlohmann::json read_json_file(const std::filesystem::path& file);

// A number for a results file: null when not finite (JSON has no NaN).
inline nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
// The number a results file holds: NaN for null or anything else that is not a number.
inline double number_of(const nlohmann::json& v) {
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace study
