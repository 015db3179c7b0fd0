#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sosvr/core/render/free_look.hpp"
#include "sosvr/core/render/render_mode.hpp"

namespace sosvr {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

glm::dvec3 lookDirection(const Pose& p) { return p.directionToWorld({0, 0, -1}); }

TEST(FreeLook, StartsAtTheCentreLookingForward) {
  const FreeLook look;
  const Pose p = look.pose(0.0);
  EXPECT_EQ(p.position, glm::dvec3(0.0));
  EXPECT_NEAR(glm::length(lookDirection(p) - glm::dvec3(0, 0, -1)), 0.0, 1e-12);
}

TEST(FreeLook, ADragTurnsByItsPixelsTimesTheRate) {
  FreeLook look;
  look.drag(100.0, 0.0, 0.0);  // right: the head turns right, i.e. towards +x
  EXPECT_NEAR(look.yaw(0.0), -25.0 * kDegree, 1e-12);
  EXPECT_GT(lookDirection(look.pose(0.0)).x, 0.4);
  look.drag(0.0, 40.0, 0.0);  // down: looks down
  EXPECT_NEAR(look.pitch(0.0), -10.0 * kDegree, 1e-12);
  EXPECT_LT(lookDirection(look.pose(0.0)).y, -0.1);
  look.drag(0.0, -10000.0, 0.0);
  EXPECT_NEAR(look.pitch(0.0), 89.0 * kDegree, 1e-12) << "pitch stops short of the pole";
}

TEST(FreeLook, AKeyHeldForOneSecondMovesByTheSpeedWhateverTheFrames) {
  FreeLook look;
  look.press(Hold::Forward, 10.0);
  for (double t = 10.0; t < 11.0; t += 0.37) look.pose(t);  // frames in between change nothing
  look.press(Hold::Forward, 10.5);                          // a repeated press neither
  look.release(Hold::Forward, 11.0);
  EXPECT_NEAR(glm::length(look.pose(20.0).position - glm::dvec3(0, 0, -0.25)), 0.0, 1e-12);
  // While held, the pose moves with time.
  look.press(Hold::Up, 20.0);
  EXPECT_NEAR(look.pose(20.4).position.y, 0.1, 1e-12);
  look.release(Hold::Up, 20.4);
  EXPECT_NEAR(look.pose(99.0).position.y, 0.1, 1e-12);
}

TEST(FreeLook, MovementFollowsTheHeadingLevel) {
  FreeLook look;
  look.drag(-360.0, 100.0, 0.0);  // turned 90° left and looking down: forward is −x, level
  look.press(Hold::Forward, 0.0);
  look.release(Hold::Forward, 2.0);
  EXPECT_NEAR(glm::length(look.pose(2.0).position - glm::dvec3(-0.5, 0, 0)), 0.0, 1e-12);
  look.press(Hold::Right, 2.0);  // right of the heading: −z
  look.release(Hold::Right, 3.0);
  EXPECT_NEAR(glm::length(look.pose(3.0).position - glm::dvec3(-0.5, 0, -0.25)), 0.0, 1e-12);
}

TEST(FreeLook, HeldArrowKeysTurnAtTheirRate) {
  FreeLook look;
  look.press(Hold::TurnLeft, 0.0);
  EXPECT_NEAR(look.yaw(1.5), 90.0 * kDegree, 1e-12);
  look.release(Hold::TurnLeft, 1.5);
  look.press(Hold::TurnDown, 1.5);
  look.releaseAll(2.0);
  EXPECT_NEAR(look.pitch(5.0), -30.0 * kDegree, 1e-12);
  EXPECT_NEAR(look.yaw(5.0), 90.0 * kDegree, 1e-12);
}

TEST(FreeLook, SpeedChangesApplyFromTheirTimeOnlyAndStayBounded) {
  FreeLook look;
  look.press(Hold::Back, 0.0);
  look.scaleSpeed(2.0, 1.0);
  look.release(Hold::Back, 2.0);
  EXPECT_NEAR(look.pose(2.0).position.z, 0.25 + 0.5, 1e-12);  // 1 s at 0.25 m/s, then 1 s at 0.5
  for (int k = 0; k < 20; ++k) look.scaleSpeed(2.0, 3.0);
  EXPECT_NEAR(look.metresPerSecond(), 4.0, 1e-12);
  look.reset();
  EXPECT_EQ(look.pose(9.0).position, glm::dvec3(0.0));
}

TEST(EyePosesFromViews, ModesFilterTheViewsCentreAndKeepTheRuntimesIpd) {
  const glm::dquat q = glm::angleAxis(0.3, glm::dvec3(0, 1, 0));
  const glm::dvec3 centre(0.1, 0.05, -0.02), half = q * glm::dvec3(0.032, 0, 0);
  const std::array<Pose, 2> views{Pose{centre - half, q}, Pose{centre + half, q}};
  const auto six = eyePosesFromViews(views, RenderMode::Stereo6Dof);
  EXPECT_NEAR(glm::length(six[0].position - views[0].position), 0.0, 1e-15);
  EXPECT_NEAR(glm::length(six[1].position - views[1].position), 0.0, 1e-15);
  const auto three = eyePosesFromViews(views, RenderMode::Stereo3Dof);
  EXPECT_NEAR(glm::length(three[0].position + half), 0.0, 1e-15) << "3-DoF: the centre at the origin, the IPD kept";
  const auto five = eyePosesFromViews(views, RenderMode::Mono5Dof);
  EXPECT_NEAR(glm::length(five[0].position - glm::dvec3(0.1, 0.0, -0.02)), 0.0, 1e-15) << "5-DoF mono: no height, both at the centre";
  EXPECT_EQ(five[0].position, five[1].position);
  EXPECT_EQ(five[1].orientation, q);
}

}  // namespace
}  // namespace sosvr
