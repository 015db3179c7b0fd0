// What a dataset requires (sosvr analyze): nearest depth, the far field's share, the parallax across the viewing
// volume in eye pixels, and the degrees of freedom that follow, on datasets whose answers are known in closed form.
#include <cmath>

#include <gtest/gtest.h>

#include "sosvr/core/geometry/render_geometry.hpp"
#include "sosvr/core/render/scene_requirements.hpp"

namespace sosvr {
namespace {

// Every panorama at one constant depth, except a quarter of each at infinity.
SosDataset constantDepth(double depth) {
  SosDataset d;
  for (auto& p : d.panoramas) {
    p.color = ColorImage(16, 8);
    p.depth = DepthImage(16, 8);
    for (size_t i = 0; i < p.depth.values.size(); ++i) p.depth.values[i] = i % 4 == 0 ? INFINITY : static_cast<float>(depth);
  }
  return d;
}

const EyeCamera kEye{Pose{}, Fov::symmetricDegrees(90.0, 90.0), 1000, 1000};

TEST(SceneRequirements, ParallaxIsTheVolumesBaselineOverTheNearestDepthInPixels) {
  const SosDataset d = constantDepth(2.0);
  const SceneRequirements r = analyzeSceneRequirements(d, kEye);
  const SosParams& p = d.manifest.params;
  EXPECT_FLOAT_EQ(r.nearestDepth, 2.0);
  const double pixel = 2.0 / 1000.0;  // tan 45° · 2 over 1000 pixels
  EXPECT_NEAR(r.horizontalParallaxPixels, 2.0 * p.radius / 2.0 / pixel, 1e-9);
  EXPECT_NEAR(r.verticalParallaxPixels, 2.0 * p.halfHeight / 2.0 / pixel, 1e-9);
  EXPECT_EQ(r.degreesOfFreedom, 6);
  // The far field: beyond it, parallax from the volume's rim stays under half a pixel; only the infinite quarter.
  EyeCamera rim = kEye;
  rim.pose.position = {p.radius, p.halfHeight, 0.0};
  EXPECT_DOUBLE_EQ(r.farFieldDistance, farFieldDistance(p, rim));
  for (double f : r.farFraction) EXPECT_DOUBLE_EQ(f, 0.25);
}

TEST(SceneRequirements, DistantContentNeedsFewerDegreesOfFreedom) {
  const SosParams p;
  const double pixel = 2.0 / 1000.0;
  // Vertical parallax under half a pixel but horizontal over: 5-DoF (vertical translation can go).
  const double between = 2.0 * p.halfHeight / (0.5 * pixel) * 1.5;
  const SceneRequirements five = analyzeSceneRequirements(constantDepth(between), kEye);
  EXPECT_LT(five.verticalParallaxPixels, 0.5);
  EXPECT_GE(five.horizontalParallaxPixels, 0.5);
  EXPECT_EQ(five.degreesOfFreedom, 5);
  // Both under half a pixel: rotation alone, 3-DoF; and content beyond the far field is all far field.
  const SceneRequirements three = analyzeSceneRequirements(constantDepth(1e6), kEye);
  EXPECT_EQ(three.degreesOfFreedom, 3);
  for (double f : three.farFraction) EXPECT_DOUBLE_EQ(f, 1.0);
  // Nothing finite at all: no parallax.
  const SceneRequirements stars = analyzeSceneRequirements(constantDepth(INFINITY), kEye);
  EXPECT_TRUE(std::isinf(stars.nearestDepth));
  EXPECT_EQ(stars.horizontalParallaxPixels, 0.0);
  EXPECT_EQ(stars.degreesOfFreedom, 3);
}

}  // namespace
}  // namespace sosvr
