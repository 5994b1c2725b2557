// The study's body-fitted reference hook (reference.body_fitted, issue 10 part 2): the rule that
// limits it to steady fixed-leaflet cases, the mapping to the engine's BodyFittedCase, and a
// one-case study writing reference.json with the embedded method's gaps.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "study/protocol.hpp"
#include "study/to_engine.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kProtocols = fs::path(AVS_TEST_DATA_DIR) / ".." / ".." / "protocols";

json fixed_leaflet_protocol() {
  std::ifstream in(kProtocols / "fixed_leaflet_stokes.json");
  return json::parse(in);
}

TEST(ReferenceHook, MapsTheCaseAndRefusesUnsteadyOrSinusCases) {
  json p = fixed_leaflet_protocol();
  p["base"]["reference"] = {{"body_fitted", true}, {"h", 0.0625}};
  // The paper's method (no pressure jump), whose gap at h = 1/16 validation.md gives; the
  // enriched default has a gap of its own (about -6 % in Q at this mesh).
  p["base"]["surface"] = {{"pressure_jump", "none"}};
  const study::Protocol protocol = study::parse_protocol(p, "t");
  ASSERT_EQ(protocol.cases.size(), 4u);
  const auto b = study::to_body_fitted_case(protocol.cases[3].config);
  EXPECT_DOUBLE_EQ(b.mesh.theta_deg, 90.0);
  EXPECT_DOUBLE_EQ(b.mesh.h, 0.0625);
  EXPECT_DOUBLE_EQ(b.mesh.hinge_x, 2.0);
  EXPECT_DOUBLE_EQ(b.mesh.leaflet_length, 0.8);
  EXPECT_DOUBLE_EQ(b.mesh.length, 6.0);
  EXPECT_DOUBLE_EQ(b.inlet_pressure, 500.0);
  EXPECT_DOUBLE_EQ(b.eta, 0.03);
  EXPECT_FALSE(b.convection);

  p["base"]["geometry"]["sinus"] = true;
  std::string message;
  try {
    study::parse_protocol(p, "t");
  } catch (const study::ProtocolError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("reference.body_fitted"), std::string::npos) << message;
}

TEST(ReferenceHook, StudyWritesReferenceJson) {
  const fs::path dir = fs::temp_directory_path() / "avs_reference_hook";
  fs::remove_all(dir);
  fs::create_directories(dir);
  json p = fixed_leaflet_protocol();
  p["name"] = "reference_hook";
  p["base"]["mesh"]["h"] = 0.0625;
  p["base"]["reference"] = {{"body_fitted", true}, {"h", 0.0625}};
  // The paper's method (no pressure jump), whose gap at h = 1/16 validation.md gives; the
  // enriched default has a gap of its own (about -6 % in Q at this mesh).
  p["base"]["surface"] = {{"pressure_jump", "none"}};
  p["sweep"]["parameters"]["valve.fixed_deg"] = json::array({45});
  p.erase("checks");
  std::ofstream(dir / "p.json") << p.dump(2);
  const std::string command = std::string(AVS_STUDY_EXE) + " " + (dir / "p.json").string() + " -o " +
                              (dir / "out").string() + " -j 1 -q --no-report > " + (dir / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(dir / "out" / "stokes_fixed_deg_45" / "reference.json");
  ASSERT_TRUE(in.good());
  const json r = json::parse(in);
  for (const char* q : {"Q", "P_visc", "F_x", "F_y", "M"}) {
    const double ref = r["body_fitted"][q], emb = r["embedded"][q], gap = r["gap"][q];
    EXPECT_NEAR(gap, (emb - ref) / std::abs(ref), 1e-12) << q;
  }
  // h = 1/16 both ways (validation.md): the body-fitted Q 448.29; the embedded Q 457.40 (+2.0 %)
  EXPECT_NEAR(r["body_fitted"]["Q"].get<double>(), 448.29, 0.01);
  EXPECT_NEAR(r["gap"]["Q"].get<double>(), 0.020, 0.002);
  EXPECT_GT(r["body_fitted"]["M"].get<double>(), 0);
  fs::remove_all(dir);
}

}  // namespace
