// Bad valve input is rejected before a run, with the parameter and value named.
#include <gtest/gtest.h>

#include "engine/common/errors.hpp"
#include "engine/mesh/structured_mesher.hpp"
#include "engine/run/valve_geometry.hpp"

using namespace engine;

namespace {

Mesh channel() {
  ChannelMeshParams mp;
  mp.h = 1.0 / 8;
  return make_half_channel(mp);
}

void expect_invalid(const RigidLeafletParams& valve, const Mesh& mesh, const char* parameter) {
  try {
    check_leaflet_fits(valve, mesh);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.parameter(), parameter) << e.what();
  }
}

}  // namespace

TEST(ValveBadInput, PaperLeafletFits) {
  RigidLeafletParams valve;
  valve.block_deg = 10;
  EXPECT_NO_THROW(check_leaflet_fits(valve, channel()));
}

TEST(ValveBadInput, LeafletLongerThanTheChannelAllows) {
  RigidLeafletParams valve;
  valve.block_deg = 45;
  valve.length = 1.2;  // at 90° the tip would be at y = -0.2, below the axis
  expect_invalid(valve, channel(), "valve.length");
}

TEST(ValveBadInput, HingeOffTheWall) {
  RigidLeafletParams valve;
  valve.block_deg = 45;
  valve.hinge = Point(2.0, 0.9);
  expect_invalid(valve, channel(), "valve.hinge");
  valve.hinge = Point(7.0, 1.0);  // beyond the outlet
  expect_invalid(valve, channel(), "valve.hinge");
}

TEST(ValveBadInput, BlockAngleAndInertiaAreValidated) {
  RigidLeafletParams valve;
  valve.block_deg = 95;
  EXPECT_THROW(validate(valve), InvalidInput);
  valve.block_deg = 45;
  valve.inertia = 0;
  try {
    validate(valve);
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("valve.inertia"), std::string::npos) << e.what();
  }
}
