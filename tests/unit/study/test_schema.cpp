// The protocol schema table (study/schema.cpp) is the one description of every key: the docs'
// key tables are generated from it (and must match docs/protocols.md), its defaults are valid,
// its bindings round-trip every CaseConfig member, and the JSON Schema document that
// `study schema` prints accepts the shipped protocols and refuses broken ones (checked with a
// small validator of the JSON Schema keywords the document uses).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "study/protocol.hpp"
#include "study/schema.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kRoot = fs::path(AVS_TEST_DATA_DIR).parent_path().parent_path();

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Schema, DocsKeyTablesAreTheGeneratedOnes) {
  const std::string docs = text_of(kRoot / "docs" / "protocols.md");
  const auto begin = docs.find(study::kDocsBegin);
  const auto end = docs.find(study::kDocsEnd);
  ASSERT_NE(begin, std::string::npos) << "docs/protocols.md has no generated-table marker";
  ASSERT_NE(end, std::string::npos);
  const std::string tables = docs.substr(begin + study::kDocsBegin.size() + 1, end - begin - study::kDocsBegin.size() - 1);
  EXPECT_EQ(tables, "\n" + study::markdown_key_tables())
      << "docs/protocols.md differs from the schema table: regenerate it with `build/study/study schema --markdown`";
}

TEST(Schema, DefaultsLieInTheirRangesAndEveryKeyRoundTrips) {
  const study::CaseConfig defaults = study::default_config();
  for (const auto& p : study::schema()) {
    SCOPED_TRACE(p.path);
    const json v = p.get(defaults);
    EXPECT_EQ(v, p.default_value);
    if (p.type == study::ValueType::number || p.type == study::ValueType::integer) {
      if (p.derived.empty()) {
        EXPECT_TRUE(p.range.contains(v.get<double>()));
      }
    }
    // set then get gives the value back, and changes that key only
    study::CaseConfig c = defaults;
    json changed = v;
    if (v.is_number()) changed = v.get<double>() + 1.0;
    if (v.is_boolean()) changed = !v.get<bool>();
    if (v.is_string()) changed = p.options.back() == v ? p.options.front() : p.options.back();
    if (v.is_null()) changed = 1.5;
    if (v.is_array()) changed = json::array({0.25, 0.5});
    p.set(c, changed);
    EXPECT_EQ(p.get(c), changed);
    for (const auto& q : study::schema())
      if (q.path != p.path) EXPECT_EQ(q.get(c), q.get(defaults)) << "setting " << p.path << " changed " << q.path;
  }
  EXPECT_EQ(study::to_json(defaults).size(), study::section_names().size());
}

// ---- a small validator for the JSON Schema keywords protocol_json_schema() uses --------------

bool valid(const json& value, const json& schema, const json& root, std::string& why, const std::string& at = "$");

bool valid(const json& value, const json& schema, const json& root, std::string& why, const std::string& at) {
  const auto fail = [&](const std::string& what) {
    why = at + ": " + what;
    return false;
  };
  if (schema.contains("$ref")) {
    const std::string ref = schema["$ref"];
    return valid(value, root["$defs"][ref.substr(std::string("#/$defs/").size())], root, why, at);
  }
  if (schema.contains("const") && value != schema["const"]) return fail("not the constant");
  if (schema.contains("enum") && std::find(schema["enum"].begin(), schema["enum"].end(), value) == schema["enum"].end())
    return fail("not one of the values");
  if (schema.contains("type")) {
    const auto is = [&](const std::string& t) {
      if (t == "number") return value.is_number();
      if (t == "integer") return value.is_number() && value.get<double>() == std::floor(value.get<double>());
      if (t == "null") return value.is_null();
      if (t == "boolean") return value.is_boolean();
      if (t == "string") return value.is_string();
      if (t == "array") return value.is_array();
      if (t == "object") return value.is_object();
      return false;
    };
    const json& t = schema["type"];
    const bool ok = t.is_array() ? std::any_of(t.begin(), t.end(), [&](const json& x) { return is(x); }) : is(t);
    if (!ok) return fail("wrong type");
  }
  if (value.is_number()) {
    const double x = value.get<double>();
    if (schema.contains("minimum") && x < schema["minimum"].get<double>()) return fail("below minimum");
    if (schema.contains("exclusiveMinimum") && x <= schema["exclusiveMinimum"].get<double>()) return fail("not above minimum");
    if (schema.contains("maximum") && x > schema["maximum"].get<double>()) return fail("above maximum");
    if (schema.contains("exclusiveMaximum") && x >= schema["exclusiveMaximum"].get<double>()) return fail("not below maximum");
  }
  if (value.is_string()) {
    if (schema.contains("maxLength") && value.get<std::string>().size() > schema["maxLength"].get<std::size_t>())
      return fail("too long");
    if (schema.contains("pattern") && !std::regex_search(value.get<std::string>(), std::regex(schema["pattern"].get<std::string>())))
      return fail("does not match the pattern");
  }
  if (value.is_array()) {
    if (schema.contains("minItems") && value.size() < schema["minItems"].get<std::size_t>()) return fail("too few items");
    if (schema.contains("items"))
      for (std::size_t i = 0; i < value.size(); ++i)
        if (!valid(value[i], schema["items"], root, why, at + "[" + std::to_string(i) + "]")) return false;
  }
  if (value.is_object()) {
    if (schema.contains("required"))
      for (const auto& k : schema["required"])
        if (!value.contains(k.get<std::string>())) return fail("missing " + k.get<std::string>());
    if (schema.contains("minProperties") && value.size() < schema["minProperties"].get<std::size_t>())
      return fail("too few properties");
    for (const auto& [key, v] : value.items()) {
      if (schema.contains("propertyNames") && !valid(json(key), schema["propertyNames"], root, why, at + "." + key))
        return false;
      if (schema.contains("properties") && schema["properties"].contains(key)) {
        if (!valid(v, schema["properties"][key], root, why, at + "." + key)) return false;
      } else if (schema.contains("additionalProperties")) {
        const json& extra = schema["additionalProperties"];
        if (extra.is_boolean() && !extra.get<bool>()) return fail("unknown key " + key);
        if (extra.is_object() && !valid(v, extra, root, why, at + "." + key)) return false;
      }
    }
  }
  return true;
}

TEST(Schema, TheJsonSchemaAcceptsTheShippedProtocolsAndRefusesBrokenOnes) {
  const json schema = study::protocol_json_schema();
  EXPECT_EQ(schema["$schema"], "https://json-schema.org/draft/2020-12/schema");
  for (const char* name : {"stenosis_grades.json", "ci_quick.json", "fixed_leaflet_stokes.json"}) {
    const json protocol = json::parse(text_of(kRoot / "protocols" / name));
    std::string why;
    EXPECT_TRUE(valid(protocol, schema, schema, why)) << name << ": " << why;
  }
  const json base = json::parse(text_of(kRoot / "protocols" / "ci_quick.json"));
  const auto refused = [&](const json::json_pointer& where, const json& value) {
    json broken = base;
    broken[where] = value;
    std::string why;
    return !valid(broken, schema, schema, why);
  };
  EXPECT_TRUE(refused("/base/valve/blok_deg"_json_pointer, 10));          // unknown key
  EXPECT_TRUE(refused("/base/mesh/h"_json_pointer, 0.5));                 // above (0, 0.25]
  EXPECT_TRUE(refused("/base/mesh/h"_json_pointer, "fine"));              // wrong type
  EXPECT_TRUE(refused("/base/time/cycles"_json_pointer, 2.5));            // not an integer
  EXPECT_TRUE(refused("/base/valve/mode"_json_pointer, "loose"));         // not a choice
  EXPECT_TRUE(refused("/checks/0/quantity"_json_pointer, "eoa_doplper")); // not a quantity
  EXPECT_FALSE(refused("/base/valve/block_deg"_json_pointer, 30));
}

}  // namespace
