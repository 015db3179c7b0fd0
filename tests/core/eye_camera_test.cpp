// Eye camera rays and projection, against hand-computed rays and the XrFovf conventions.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/test_random.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "test_numbers.hpp"

namespace sosvr {
namespace {

using test::kPi;

EyeCamera squareCamera() {
  EyeCamera eye;
  eye.fov = Fov::symmetricDegrees(90.0, 90.0);
  eye.width = 4;
  eye.height = 4;
  return eye;
}

TEST(EyeCamera, PixelRaysMatchHandComputedOnes) {
  const EyeCamera eye = squareCamera();
  // 90°×90° over 4×4: tan spans [−1, 1]; pixel 0 centre at x = −1 + 0.5/4·2 = −0.75, row 0 at y = +0.75.
  EXPECT_LT(glm::length(eye.pixelRay(0, 0) - glm::normalize(glm::dvec3(-0.75, 0.75, -1.0))), 1e-15);
  EXPECT_LT(glm::length(eye.pixelRay(3, 3) - glm::normalize(glm::dvec3(0.75, -0.75, -1.0))), 1e-15);
  EXPECT_LT(glm::length(eye.pixelRay(2, 1) - glm::normalize(glm::dvec3(0.25, 0.25, -1.0))), 1e-15);
}

TEST(EyeCamera, AsymmetricFovFollowsXrFovf) {
  EyeCamera eye;
  eye.fov = {-kPi / 4, std::atan(0.5), std::atan(2.0), -kPi / 4};  // left −45°, right 26.6°, up 63.4°, down −45°
  eye.width = 3;
  eye.height = 6;
  // x spans [−1, 0.5] over 3 columns; y spans [2, −1] over 6 rows.
  EXPECT_LT(glm::length(eye.localRay(0.0, 0.0) - glm::normalize(glm::dvec3(-1.0, 2.0, -1.0))), 1e-15);
  EXPECT_LT(glm::length(eye.localRay(3.0, 6.0) - glm::normalize(glm::dvec3(0.5, -1.0, -1.0))), 1e-15);
  EXPECT_LT(glm::length(eye.pixelRay(1, 2) - glm::normalize(glm::dvec3(-0.25, 0.75, -1.0))), 1e-15);
}

TEST(EyeCamera, RotatedPoseTurnsTheRays) {
  EyeCamera eye = squareCamera();
  // Yaw 90° to the left (counter-clockwise about +y): the forward ray −z turns to −x.
  eye.pose.orientation = glm::angleAxis(kPi / 2, glm::dvec3(0, 1, 0));
  const glm::dvec3 forward = eye.pose.directionToWorld({0, 0, -1});
  EXPECT_LT(glm::length(forward - glm::dvec3(-1, 0, 0)), 1e-15);
}

TEST(EyeCamera, ProjectInvertsPixelRayFromAnyPose) {
  test::Random rng(5);
  for (int n = 0; n < 2000; ++n) {
    EyeCamera eye;
    eye.fov = {-0.9, 0.8, 0.95, -0.85};
    eye.width = 1344;
    eye.height = 1600;
    // Poses far outside the SOS viewing cylinder too: projection must not care.
    eye.pose.position = {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
    eye.pose.orientation = glm::normalize(glm::dquat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
    const int u = rng.integer(0, 1343), v = rng.integer(0, 1599);
    const double t = rng.logUniform(0.01, 1e5);
    const glm::dvec3 ray = eye.pixelRay(u, v);
    for (const HomogeneousPoint& p :
         {HomogeneousPoint::finite(eye.pose.position + t * ray), HomogeneousPoint::atInfinity(ray)}) {
      const auto proj = eye.project(p);
      ASSERT_TRUE(proj);
      EXPECT_NEAR(proj->x, u + 0.5, 1e-6);
      EXPECT_NEAR(proj->y, v + 0.5, 1e-6);
      if (p.isAtInfinity()) {
        EXPECT_TRUE(std::isinf(proj->distance));
      } else {
        EXPECT_NEAR(proj->distance, t, 1e-9 * t);
      }
    }
    EXPECT_FALSE(eye.project(HomogeneousPoint::finite(eye.pose.position - ray)));  // behind the eye
  }
}

TEST(EyeCamera, EyeOutsideTheViewingCylinderSeesSosPointsWhereTheyAre) {
  // An SOS point seen from an eye 2 m away from the rig projects to the pixel whose ray passes through it.
  const SosParams params;
  EyeCamera eye;
  eye.fov = Fov::symmetricDegrees(100, 110);
  eye.width = 1344;
  eye.height = 1600;
  eye.pose.position = {2.0, 0.5, 1.0};
  const HomogeneousPoint p = forwardMap(params, {1, 1}, -2.0, 0.1, 1.0 / 3.0);
  eye.pose.orientation = glm::quatLookAt(glm::normalize(p.cartesian() - eye.pose.position), glm::dvec3(0, 1, 0));
  const auto proj = eye.project(p);
  ASSERT_TRUE(proj);
  EXPECT_NEAR(proj->x, 672.0, 1e-6);
  EXPECT_NEAR(proj->y, 800.0, 1e-6);
  EXPECT_NEAR(proj->distance, glm::length(p.cartesian() - eye.pose.position), 1e-12);
}

TEST(Fov, ValidationRejectsDegenerateOrNonFiniteAngles) {
  EXPECT_NO_THROW(Fov::symmetricDegrees(100, 110).validate());
  EXPECT_THROW((Fov{0.5, -0.5, 0.5, -0.5}.validate()), Error);
  EXPECT_THROW((Fov{-0.5, 0.5, -0.5, 0.5}.validate()), Error);
  EXPECT_THROW((Fov{-2.0, 0.5, 0.5, -0.5}.validate()), Error);
  EXPECT_THROW((Fov{std::nan(""), 0.5, 0.5, -0.5}.validate()), Error);
}

}  // namespace
}  // namespace sosvr
