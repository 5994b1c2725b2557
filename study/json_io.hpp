#pragma once
// JSON files of the study: written atomically (temporary file + rename, contract/atomic_file), read with a
// clear error naming the file.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace study {

// Pretty-printed (2 spaces), keys sorted, a final newline. Non-finite numbers must already be null.
void write_json_atomically(const std::filesystem::path& file, const nlohmann::json& value);
// Throws contract::Error naming the file when it is missing or not valid JSON.
nlohmann::json read_json_file(const std::filesystem::path& file);

}  // namespace study
