#pragma once
// Error attribution while one case is resolved (shared by protocol_config.cpp and
// config_rules.cpp; not part of the public API): which JSON path a value came from (the base,
// the case, a sweep entry, or a default made invalid by another value) and the case it belongs
// to, so every ProtocolError names where to fix it.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "study/protocol.hpp"

namespace study::detail {

class Resolver {
 public:
  Resolver(const nlohmann::json& merged, const Origins& origins, std::string defaults_path, std::string own_path,
           std::string case_name);

  // The value the protocol gives for section.key, or null when absent.
  const nlohmann::json* find(const std::string& section, const std::string& key) const;
  bool given(const std::string& section, const std::string& key) const { return find(section, key) != nullptr; }
  // Where section.key is (or, when absent, where to add it).
  std::string path(const std::string& section, const std::string& key) const;

  // An error about section.key; `current` is the value in use (reported when the key is absent);
  // `element`: the index of an array element.
  [[noreturn]] void fail(const std::string& section, const std::string& key, const nlohmann::json& current,
                         const std::string& reason, std::optional<std::size_t> element = std::nullopt) const;
  // An error about a required key that is absent.
  [[noreturn]] void missing(const std::string& section, const std::string& key, const std::string& reason) const;
  // An error about a key given by its "section.key" path.
  [[noreturn]] void fail_at(const std::string& parameter, const nlohmann::json& current, const std::string& reason) const;

 private:
  const nlohmann::json& merged_;
  const Origins& origins_;
  std::string defaults_path_, own_path_, case_name_;
};

}  // namespace study::detail
