#pragma once
// The reader's size limits (docs/robustness.md): a protocol is a file people pass around, edit by
// hand and generate by script, so every size the reader or a case would allocate is bounded and
// checked before it is built. Each refusal is a ProtocolError naming the JSON path and the limit.
#include <cstddef>
#include <string_view>

namespace study {

struct ReaderLimits {
  static constexpr std::size_t file_bytes = 1 << 20;      // 1 MiB: the largest protocol file
  static constexpr int depth = 32;                         // nesting of objects and arrays
  static constexpr std::size_t string_bytes = 4096;        // any string or key
  static constexpr std::size_t array_elements = 10000;     // any array
  static constexpr long default_max_cases = 1000;          // cases of one protocol (limits.max_cases)
  static constexpr long max_cases_ceiling = 100000;        // the largest limits.max_cases
  static constexpr double steps = 1e7;                     // time steps of one case (t_end / dt)
  static constexpr double triangles = 2e6;                 // cells of one case's mesh
  static constexpr double candidate_sections = 10000;      // vena-contracta candidates of one case
  static constexpr double section_points = 2e6;            // sampled points per step of one case
};

// The raw text, before any parser sees it (nlohmann::json recurses once per nesting level and
// overflows the stack at about 70 000): its size, its nesting depth, the length of every string
// and the element count of every array. Throws ProtocolError naming the path where a limit is
// passed. Malformed JSON is left to the parser (which reports line and column).
void check_text_limits(std::string_view text);

}  // namespace study
