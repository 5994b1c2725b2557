#include "study/json_io.hpp"

#include <fstream>

#include "engine/common/errors.hpp"
#include "engine/io/atomic_file.hpp"

namespace study {

void write_json_atomically(const std::filesystem::path& file, const nlohmann::json& value) {
  engine::write_file_atomically(file, [&](std::ostream& out) { out << value.dump(2) << '\n'; });
}

nlohmann::json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw engine::Error(file.string() + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw engine::Error(file.string() + ": " + e.what());
  }
}

}  // namespace study
