// Hostile protocols (issue 13): every size the reader or a case would allocate is checked before
// it is built, and each refusal is a ProtocolError naming the JSON path and the limit. One test per
// defect found by mutating the shipped protocols; the time bounds are generous (10 to 100 times
// what the refusals take here) and only there to catch a return of the quadratic or
// allocate-then-check behaviour, which took 80 s and more.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "study/protocol.hpp"
#include "study/protocol_limits.hpp"

namespace {

using nlohmann::json;
using study::ProtocolError;
using study::ReaderLimits;
using Clock = std::chrono::steady_clock;

struct Refusal {
  bool refused = false;
  std::string path, message;
  double seconds = 0;
};

Refusal read_text(const std::string& text) {
  Refusal r;
  const auto start = Clock::now();
  try {
    study::parse_protocol_text(text, "t");
  } catch (const ProtocolError& e) {
    r.refused = true;
    r.path = e.path();
    r.message = e.what();
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

Refusal read_json(const json& protocol) { return read_text(protocol.dump()); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A sweep of the base over `parameters` with `per_list` distinct values each.
json sweep_of(const std::vector<std::string>& parameters, int per_list) {
  json lists = json::object();
  for (const auto& p : parameters) {
    json values = json::array();
    for (int i = 0; i < per_list; ++i) values.push_back(1e-3 * (i + 1));
    lists[p] = values;
  }
  return {{"sweep", {{"parameters", lists}}}};
}

}  // namespace

TEST(ReaderLimits, DeepNestingIsRefusedBeforeTheParserRecursesWithItsPath) {
  // 70 000 levels crashed the reader (stack overflow in nlohmann::json's recursive parser).
  const std::string deep = R"({"base": {"valve": {"length": )" + std::string(70000, '[') + std::string(70000, ']') + "}}}";
  const Refusal r = read_text(deep);
  ASSERT_TRUE(r.refused);
  EXPECT_EQ(r.path.rfind("base.valve.length[0][0]", 0), 0u) << r.message;
  EXPECT_TRUE(contains(r.message, "nested deeper than 32 levels")) << r.message;
  // Exactly at the limit the nesting itself is accepted (then refused as a wrong type).
  const std::string ok = std::string(ReaderLimits::depth, '[') + std::string(ReaderLimits::depth, ']');
  EXPECT_TRUE(contains(read_text(ok).message, "a protocol must be a JSON object")) << read_text(ok).message;
  const std::string over = std::string(ReaderLimits::depth + 1, '[') + std::string(ReaderLimits::depth + 1, ']');
  EXPECT_TRUE(contains(read_text(over).message, "nested deeper")) << read_text(over).message;
}

TEST(ReaderLimits, FileStringAndArraySizesAreBounded) {
  const Refusal big = read_text(std::string(ReaderLimits::file_bytes + 1, ' '));
  EXPECT_TRUE(big.refused && big.path.empty() && contains(big.message, "at most 1048576")) << big.message;

  const Refusal text = read_json({{"description", std::string(ReaderLimits::string_bytes + 1, 'x')}});
  EXPECT_EQ(text.path, "description") << text.message;
  EXPECT_TRUE(contains(text.message, "a string of 4097 bytes: at most 4096")) << text.message;
  const Refusal key = read_json({{"base", {{std::string(5000, 'k'), 1}}}});
  EXPECT_EQ(key.path, "base") << key.message;
  EXPECT_TRUE(contains(key.message, "a key of 5000 bytes")) << key.message;
  // A top-level key has no enclosing path: it names its first 32 bytes (found by the fuzzer).
  const Refusal top = read_json({{std::string(4103, 't'), 1}});
  EXPECT_EQ(top.path, std::string(32, 't') + "…") << top.message;
  EXPECT_TRUE(contains(top.message, "a key of 4103 bytes")) << top.message;
  // A bare over-long string is not a protocol, whatever its length.
  const Refusal bare = read_text("\"" + std::string(5000, 's') + "\"");
  EXPECT_TRUE(contains(bare.message, "a protocol must be a JSON object")) << bare.message;
  // An escaped quote does not end the string: the string stays one token.
  EXPECT_FALSE(read_json({{"description", "a \"quoted\" [ { word"}}).refused);

  json array = json::array();
  for (std::size_t i = 0; i <= ReaderLimits::array_elements; ++i) array.push_back(0.5);
  const Refusal long_array = read_json({{"base", {{"output", {{"snapshot_times", array}}}}}});
  EXPECT_EQ(long_array.path, "base.output.snapshot_times") << long_array.message;
  EXPECT_TRUE(contains(long_array.message, "more than 10000 elements")) << long_array.message;
  EXPECT_TRUE(contains(read_json(array).message, "a protocol must be a JSON object")) << read_json(array).message;
}

TEST(ReaderLimits, ASweepsCaseCountIsAProductCheckedBeforeExpansion) {
  // 10^6 cases ended in std::bad_alloc after 3.75 GB; 10^5 spent 80 s in a duplicate check.
  const Refusal million = read_json(sweep_of({"time.dt", "mesh.h", "valve.inertia"}, 100));
  EXPECT_EQ(million.path, "sweep.parameters") << million.message;
  EXPECT_TRUE(contains(million.message, "generates 1000000 cases: at most limits.max_cases = 1000")) << million.message;
  EXPECT_TRUE(contains(million.message, "split the study")) << million.message;  // past the ceiling
  EXPECT_LT(million.seconds, 5.0);

  json hundred_thousand = sweep_of({"valve.inertia", "fluid.rho"}, 317);  // 100 489 cases
  const Refusal h = read_json(hundred_thousand);
  EXPECT_TRUE(contains(h.message, "generates 100489 cases")) << h.message;
  EXPECT_LT(h.seconds, 5.0);

  json raisable = sweep_of({"valve.inertia", "fluid.rho"}, 40);  // 1600 cases
  const Refusal r = read_json(raisable);
  EXPECT_TRUE(contains(r.message, R"(raise it with {"limits": {"max_cases": 1600}})")) << r.message;
  raisable["limits"] = {{"max_cases", 1600}};
  raisable["base"] = {{"mesh", {{"h", 0.0625}}}};
  const auto start = Clock::now();
  const study::Protocol p = study::parse_protocol_text(raisable.dump(), "t");
  EXPECT_EQ(p.cases.size(), 1600u);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 60.0);

  // With explicit cases the count is cases × sweep; a list of cases alone is bounded too.
  json with_cases = sweep_of({"valve.inertia"}, 600);
  with_cases["cases"] = {{{"name", "a"}}, {{"name", "b"}}};
  EXPECT_TRUE(contains(read_json(with_cases).message, "with the cases, the sweep generates 1200 cases"));
  json listed = {{"limits", {{"max_cases", 2}}}, {"cases", {{{"name", "a"}}, {{"name", "b"}}, {{"name", "c"}}}}};
  const Refusal l = read_json(listed);
  EXPECT_EQ(l.path, "cases") << l.message;
  EXPECT_TRUE(contains(l.message, "lists 3 cases: at most limits.max_cases = 2")) << l.message;

  EXPECT_TRUE(contains(read_json({{"limits", {{"max_cases", 0}}}}).message, "limits.max_cases = 0: must be an integer in [1, 100000]"));
  EXPECT_TRUE(contains(read_json({{"base", {{"limits", {{"max_cases", 5}}}}}}).message,
                       "base.limits.max_cases: unknown key: limits.max_cases is protocol-wide"));
}

TEST(ReaderLimits, ACasesSizesAreBoundedBeforeItRuns) {
  // Each of these was accepted and then looped, allocated past 1 GB or overflowed the step count.
  const auto refusal = [](json base) { return read_json({{"base", base}}); };
  Refusal r = refusal({{"sections", {{"spacing", 1e-12}}}});
  EXPECT_EQ(r.path, "base.sections.spacing") << r.message;
  EXPECT_TRUE(contains(r.message, "vena-contracta candidate sections: at most 10000")) << r.message;
  r = refusal({{"sections", {{"samples", 100000}}}});
  EXPECT_EQ(r.path, "base.sections.samples") << r.message;
  EXPECT_TRUE(contains(r.message, "sampled points per step")) << r.message;
  r = refusal({{"mesh", {{"h", 0.001}}}});
  EXPECT_EQ(r.path, "base.mesh.h") << r.message;
  EXPECT_TRUE(contains(r.message, "gives a mesh of about 12000000 triangles: a case may have at most 2e+06")) << r.message;
  r = refusal({{"mesh", {{"h", 0.005}, {"refinement", 8}, {"refine_begin", 1.0}, {"refine_end", 5.0}}}});
  EXPECT_TRUE(contains(r.message, "base.mesh.h = 0.005: gives a mesh of about 3280000 triangles")) << r.message;
  r = refusal({{"time", {{"dt", 1e-300}}}});
  EXPECT_EQ(r.path, "base.time.dt") << r.message;
  EXPECT_TRUE(contains(r.message, "= 4e+300 time steps: a case may have at most 1e+07")) << r.message;
  r = refusal({{"inlet", {{"t4", 1e300}}}});
  EXPECT_EQ(r.path, "base.inlet.t4") << r.message;
  EXPECT_TRUE(contains(r.message, "time steps: a case may have at most 1e+07")) << r.message;
  r = refusal({{"inlet", {{"t1", 1e-6}, {"t2", 2e-6}, {"t3", 3e-6}, {"t4", 4e-6}}}, {"time", {{"cycles", 1000}}}});
  EXPECT_EQ(r.path, "base.inlet.t4") << r.message;
  EXPECT_TRUE(contains(r.message, "a period needs at least 10")) << r.message;
  r = refusal({{"time", {{"cycles", 2147483647}}}});
  EXPECT_EQ(r.path, "base.time.cycles") << r.message;
  r = refusal({{"output", {{"checkpoint_every", 9223372036854775807LL}}}});
  EXPECT_TRUE(contains(r.message, "base.output.checkpoint_every = 9223372036854775807: must be an integer of at most 1e+15"))
      << r.message;
  // Accepted by the old reader, refused by the engine after setup (a singular multiplier system).
  r = refusal({{"valve", {{"length", 1e-300}}}});
  EXPECT_EQ(r.path, "base.valve.length") << r.message;
  EXPECT_TRUE(contains(r.message, "must be at least two mesh cells")) << r.message;
  EXPECT_FALSE(refusal({{"mesh", {{"h", 0.0625}}}, {"valve", {{"length", 0.125}}}}).refused);
  // Accepted, then a singular fluid matrix at setup (UMFPACK); 1e-8 still runs (measured).
  r = refusal({{"fluid", {{"pressure_stabilisation", 1e-300}}}});
  EXPECT_TRUE(contains(r.message, "base.fluid.pressure_stabilisation = 1e-300: must be at least 1e-06")) << r.message;
  r = refusal({{"limits", {{"memory_mb", -1}}}});
  EXPECT_EQ(r.path, "base.limits.memory_mb") << r.message;
}

TEST(ReaderLimits, NamesThatMakeBadFolders) {
  // "a..b" passed the name rule and then the report refused the folder after every case had run.
  Refusal r = read_json({{"cases", {{{"name", "a..b"}}}}});
  EXPECT_EQ(r.path, "cases[0].name") << r.message;
  EXPECT_TRUE(contains(r.message, "must not contain \"..\"")) << r.message;
  // block10 and BLOCK10 collide on case-insensitive file systems.
  r = read_json({{"cases", {{{"name", "block10"}}, {{"name", "BLOCK10"}}}}});
  EXPECT_EQ(r.path, "cases[1].name") << r.message;
  EXPECT_TRUE(contains(r.message, "equals the case name \"block10\" up to letter case")) << r.message;
  for (const char* reserved : {"summary.json", "Summary.CSV", "protocol.json", "REPORT"}) {
    r = read_json({{"cases", {{{"name", reserved}}}}});
    EXPECT_TRUE(contains(r.message, "is reserved")) << reserved << ": " << r.message;
  }
  EXPECT_TRUE(contains(read_json({{"name", "x..y"}}).message, "name = \"x..y\": must not contain"));
  EXPECT_FALSE(read_json({{"cases", {{{"name", "a.b"}}, {{"name", "a_b"}}}}, {"base", {{"mesh", {{"h", 0.0625}}}}}}).refused);
}

TEST(ReaderLimits, AnEmptyKeyIsNamedWithItsPath) {
  Refusal r = read_json({{"", 1}});
  EXPECT_EQ(r.path, "[\"\"]") << r.message;
  EXPECT_TRUE(contains(r.message, "[\"\"]: unknown key")) << r.message;
  r = read_json({{"base", {{"valve", {{"", 1}}}}}});
  EXPECT_EQ(r.path, "base.valve[\"\"]") << r.message;
}
