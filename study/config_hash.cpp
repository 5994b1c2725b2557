#include "study/config_hash.hpp"

#include <cstdio>

namespace study {

std::uint64_t fnv1a64(std::string_view text, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string config_hash(std::string_view canonical_config, std::string_view code_version) {
  // A separator that cannot occur in JSON text keeps ("ab", "c") and ("a", "bc") apart.
  const std::uint64_t h = fnv1a64(code_version, fnv1a64("\x01", fnv1a64(canonical_config)));
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h));
  return text;
}

}  // namespace study
