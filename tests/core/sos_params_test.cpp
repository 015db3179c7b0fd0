// Invalid SOS parameters are rejected with a message naming the field, never clamped.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/sos_params.hpp"

namespace sosvr {
namespace {

std::string validationMessage(const SosParams& p) {
  try {
    p.validate();
  } catch (const Error& e) {
    return e.what();
  }
  return "valid";
}

TEST(SosParams, DefaultsAreThePapersRig) {
  const SosParams p;
  EXPECT_EQ(p.radius, 0.20);       // 40 cm diameter
  EXPECT_EQ(p.halfHeight, 0.10);   // planes 20 cm apart
  EXPECT_EQ(p.profile, RadiusProfile::Cosine);
  EXPECT_EQ(validationMessage(p), "valid");
}

TEST(SosParams, RejectsNegativeOrNonFiniteSizes) {
  SosParams p;
  p.radius = -0.1;
  EXPECT_NE(validationMessage(p).find("radius"), std::string::npos);
  p.radius = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(validationMessage(p).find("radius"), std::string::npos);
  p.radius = std::numeric_limits<double>::infinity();
  EXPECT_NE(validationMessage(p).find("radius"), std::string::npos);
  p = SosParams{};
  p.halfHeight = -1e-9;
  EXPECT_NE(validationMessage(p).find("half height"), std::string::npos);
  p.halfHeight = std::nan("");
  EXPECT_NE(validationMessage(p).find("half height"), std::string::npos);
  p = SosParams{};
  p.radius = 0.0;  // a degenerate SOS is valid: plain panoramas
  p.halfHeight = 0.0;
  EXPECT_EQ(validationMessage(p), "valid");
}

// A unit slip (centimetres or millimetres written as metres) is valid geometry but almost never meant: one warning
// line per suspicious value, naming it and the unit; the paper's rig and a plain panorama (ρ = 0) raise none.
TEST(SosParams, ImplausibleLengthsAreWarnedAboutNotRejected) {
  EXPECT_TRUE(SosParams{}.plausibilityWarnings().empty());
  SosParams plain;
  plain.radius = 0.0;
  EXPECT_TRUE(plain.plausibilityWarnings().empty());
  SosParams p;
  p.radius = 300.0;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(p.plausibilityWarnings(), (std::vector<std::string>{"radius 300 m is beyond 10 m (SOS lengths are metres)"}));
  p = SosParams{};
  p.halfHeight = 1e9;
  EXPECT_EQ(p.plausibilityWarnings(), (std::vector<std::string>{"half_height 1e+09 m is beyond 10 m (SOS lengths are metres)",
                                                                "half_height 1e+09 m is more than 10 times the radius 0.2 m (SOS lengths are metres)"}));
  p = SosParams{};
  p.radius = 0.01;  // 1 cm: half_height 0.1 m is 10x it: still fine; 0.11 m is not
  EXPECT_TRUE(p.plausibilityWarnings().empty());
  p.halfHeight = 0.11;
  ASSERT_EQ(p.plausibilityWarnings().size(), 1u);
  EXPECT_NE(p.plausibilityWarnings()[0].find("more than 10 times the radius 0.01 m"), std::string::npos);
}

TEST(SosParams, RejectsUnknownProfiles) {
  EXPECT_EQ(parseRadiusProfile("pole_merge"), RadiusProfile::PoleMerge);
  try {
    parseRadiusProfile("cylindrical");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown radius profile 'cylindrical'"), std::string::npos);
  }
  SosParams p;
  p.profile = static_cast<RadiusProfile>(17);
  EXPECT_NE(validationMessage(p).find("profile"), std::string::npos);
}

TEST(SosParams, RejectsInvertedPoleMergeAngles) {
  SosParams p;
  p.profile = RadiusProfile::PoleMerge;
  p.poleMergeFrom = 1.3;
  p.poleMergeTo = 1.0;
  EXPECT_NE(validationMessage(p).find("pole_merge"), std::string::npos);
}

TEST(SosParams, RadiusProfilesMatchDesign) {
  SosParams p;
  EXPECT_DOUBLE_EQ(p.rayOriginRadius(std::acos(0.25)), 0.05);
  p.profile = RadiusProfile::Constant;
  EXPECT_EQ(p.rayOriginRadius(1.5), 0.2);
  p.profile = RadiusProfile::PoleMerge;
  const double deg = std::acos(-1.0) / 180;
  EXPECT_EQ(p.rayOriginRadius(59 * deg), 0.2);
  EXPECT_NEAR(p.rayOriginRadius(-67.5 * deg), 0.2 * std::cos(std::acos(-1.0) / 4), 1e-15);
  EXPECT_EQ(p.rayOriginRadius(80 * deg), 0.0);
}

}  // namespace
}  // namespace sosvr
