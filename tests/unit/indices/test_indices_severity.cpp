// The paper's severity classes (SPEC §4, INDICES-REFERENCE A6) and their n/a below 1 m/s.
#include <gtest/gtest.h>

#include "indices/severity.hpp"

namespace indices {
namespace {

TEST(Severity, GradientClassesAtTheThresholds) {
  // TPG > 20 significant, > 50 severe (strict inequalities: 20 and 50 themselves fall below).
  EXPECT_EQ(classify_gradient(10.0, 3.0).grade, GradientClass::not_significant);
  EXPECT_EQ(classify_gradient(20.0, 3.0).grade, GradientClass::not_significant);
  EXPECT_EQ(classify_gradient(20.5, 3.0).grade, GradientClass::significant);
  EXPECT_EQ(classify_gradient(50.0, 3.0).grade, GradientClass::significant);
  EXPECT_EQ(classify_gradient(50.5, 4.5).grade, GradientClass::severe);
  EXPECT_TRUE(classify_gradient(50.5, 4.5).reason.empty());
  EXPECT_EQ(to_string(GradientClass::significant), "significant");
}

TEST(Severity, AreaClassesAtTheThresholds) {
  // EOA > 1.5 mild, (1, 1.5] moderate, <= 1 severe.
  EXPECT_EQ(classify_area(1.6, 2.0).grade, AreaClass::mild);
  EXPECT_EQ(classify_area(1.5, 2.0).grade, AreaClass::moderate);
  EXPECT_EQ(classify_area(1.01, 2.0).grade, AreaClass::moderate);
  EXPECT_EQ(classify_area(1.0, 2.0).grade, AreaClass::severe);
  EXPECT_EQ(classify_area(0.6, 4.2).grade, AreaClass::severe);
  EXPECT_EQ(to_string(AreaClass::moderate), "moderate");
}

TEST(Severity, ScaleFreeVelocityRatioClassesAtTheThresholds) {
  // DVI > 0.50 mild, [0.25, 0.50] moderate, < 0.25 severe (EACVI/ASE 2017), at any scale.
  EXPECT_EQ(classify_velocity_ratio(0.9).grade, AreaClass::mild);
  EXPECT_EQ(classify_velocity_ratio(0.5).grade, AreaClass::moderate);
  EXPECT_EQ(classify_velocity_ratio(0.25).grade, AreaClass::moderate);
  EXPECT_EQ(classify_velocity_ratio(0.2499).grade, AreaClass::severe);
  EXPECT_TRUE(classify_velocity_ratio(0.1).reason.empty());
  EXPECT_THROW(classify_velocity_ratio(0.0), std::invalid_argument);
}

TEST(Severity, NotApplicableBelowOneMetrePerSecond) {
  // The paper's case peaks near 0.32 m/s: the clinical thresholds do not apply, whatever the value.
  const GradientSeverity gradient = classify_gradient(80.0, 0.32);
  EXPECT_EQ(gradient.grade, GradientClass::not_applicable);
  EXPECT_NE(gradient.reason.find("below 1 m/s"), std::string::npos) << gradient.reason;
  EXPECT_EQ(to_string(gradient.grade), "n/a");
  const AreaSeverity area = classify_area(0.5, 0.999);
  EXPECT_EQ(area.grade, AreaClass::not_applicable);
  EXPECT_NE(area.reason.find("0.999 m/s"), std::string::npos) << area.reason;
  EXPECT_EQ(to_string(area.grade), "n/a");
  EXPECT_EQ(classify_area(0.5, 1.0).grade, AreaClass::severe);  // 1 m/s itself applies
}

}  // namespace
}  // namespace indices
