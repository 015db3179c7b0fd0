// The study's render modes: which head motion each lets through, and where the eyes go.
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/render/render_mode.hpp"

namespace sosvr {
namespace {

Pose turnedHead() {
  Pose head;
  head.position = {0.1, 0.05, -0.2};
  head.orientation = glm::angleAxis(std::numbers::pi / 2, glm::dvec3(0, 1, 0));  // looking along −x
  return head;
}

TEST(RenderMode, NumbersAndNamesFollowThePaper) {
  EXPECT_EQ(parseRenderMode("1"), RenderMode::Mono3Dof);
  EXPECT_EQ(parseRenderMode("6"), RenderMode::Stereo6Dof);
  EXPECT_EQ(parseRenderMode("stereo-5dof"), RenderMode::Stereo5Dof);
  EXPECT_EQ(renderModeName(RenderMode::Mono6Dof), "mono-6dof");
  EXPECT_THROW(parseRenderMode("7"), Error);
  EXPECT_THROW(parseRenderMode("0"), Error);
  EXPECT_THROW(parseRenderMode("stereo"), Error);
  for (int m = 1; m <= 6; ++m) {
    const auto mode = static_cast<RenderMode>(m);
    EXPECT_EQ(isStereo(mode), m % 2 == 0);
    EXPECT_EQ(degreesOfFreedom(mode), m <= 2 ? 3 : m <= 4 ? 5 : 6);
  }
}

TEST(RenderMode, ThreeDofIgnoresTranslationButKeepsRotation) {
  const Pose head = turnedHead();
  const Pose f = filterHeadPose(head, RenderMode::Stereo3Dof);
  EXPECT_EQ(f.position, glm::dvec3(0.0));
  EXPECT_EQ(f.orientation, head.orientation);
}

TEST(RenderMode, FiveDofIgnoresOnlyVerticalTranslation) {
  const Pose f = filterHeadPose(turnedHead(), RenderMode::Mono5Dof);
  EXPECT_EQ(f.position, glm::dvec3(0.1, 0.0, -0.2));
}

TEST(RenderMode, SixDofKeepsEverything) {
  EXPECT_EQ(filterHeadPose(turnedHead(), RenderMode::Stereo6Dof).position, turnedHead().position);
}

TEST(RenderMode, StereoEyesSitHalfAnIpdAlongTheHeadsRight) {
  const auto eyes = eyePoses(turnedHead(), RenderMode::Stereo6Dof, 0.064);
  // The head looks along −x, so its right (+x local) is world −z... rotating +x by +90° about y gives −z.
  EXPECT_LT(glm::length(eyes[0].position - glm::dvec3(0.1, 0.05, -0.2 + 0.032)), 1e-15);
  EXPECT_LT(glm::length(eyes[1].position - glm::dvec3(0.1, 0.05, -0.2 - 0.032)), 1e-15);
  EXPECT_EQ(eyes[0].orientation, turnedHead().orientation);
  // 3-DoF stereo: eyes rotate about the fixed head centre at the origin.
  const auto fixed = eyePoses(turnedHead(), RenderMode::Stereo3Dof, 0.064);
  EXPECT_LT(glm::length(fixed[1].position - glm::dvec3(0, 0, -0.032)), 1e-15);
}

TEST(RenderMode, MonoPutsBothEyesAtTheHead) {
  const auto eyes = eyePoses(turnedHead(), RenderMode::Mono6Dof, 0.064);
  EXPECT_EQ(eyes[0].position, turnedHead().position);
  EXPECT_EQ(eyes[1].position, turnedHead().position);
  const auto zeroIpd = eyePoses(turnedHead(), RenderMode::Stereo6Dof, 0.0);
  EXPECT_EQ(zeroIpd[0].position, zeroIpd[1].position);
}

TEST(RenderMode, RejectsNegativeOrNonFiniteIpd) {
  EXPECT_THROW(eyePoses(Pose{}, RenderMode::Stereo6Dof, -0.01), Error);
  EXPECT_THROW(eyePoses(Pose{}, RenderMode::Stereo6Dof, std::nan("")), Error);
}

}  // namespace
}  // namespace sosvr
