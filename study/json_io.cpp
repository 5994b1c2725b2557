#include "study/json_io.hpp"

#include "results/atomic_file.hpp"
#include "results/error.hpp"

namespace study {

void write_json_atomically(const std::filesystem::path& file, const nlohmann::json& value) {
  results::write_file_atomically(file, value.dump(2) + '\n');
}

nlohmann::json read_json_file(const std::filesystem::path& file) {
  const std::string text = results::read_file(file);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw results::Error(file.string() + ": " + e.what());
  }
}

}  // namespace study
