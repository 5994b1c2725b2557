#include "study/json_io.hpp"

#include "contract/atomic_file.hpp"
#include "contract/error.hpp"

namespace study {

void write_json_atomically(const std::filesystem::path& file, const nlohmann::json& value) {
  contract::write_file_atomically(file, value.dump(2) + '\n');
}

nlohmann::json read_json_file(const std::filesystem::path& file) {
  const std::string text = contract::read_file(file);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw contract::Error(file.string() + ": " + e.what());
  }
}

}  // namespace study
