// Random viewpoints: inside the viewing cylinder for `volume`, the paper's 90% bounds for `head90`.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sosvr/core/scenes/viewpoints.hpp"

namespace sosvr {
namespace {

TEST(Viewpoints, VolumePosesFillTheViewingCylinder) {
  const SosParams params;
  const auto poses = randomViewpoints(20000, 3, params, ViewpointRegion::Volume);
  ASSERT_EQ(poses.size(), 20000u);
  int outerHalf = 0;
  for (const auto& p : poses) {
    const double r = std::hypot(p.position.x, p.position.z);
    EXPECT_LE(r, params.radius);
    EXPECT_LE(std::abs(p.position.y), params.halfHeight);
    EXPECT_NEAR(glm::length(p.orientation), 1.0, 1e-12);
    outerHalf += r > params.radius / std::sqrt(2.0);
  }
  EXPECT_NEAR(outerHalf / 20000.0, 0.5, 0.02);  // uniform in area: half the disc lies beyond ρ/√2
}

TEST(Viewpoints, Head90MatchesThePapersNinetiethPercentiles) {
  const auto poses = randomViewpoints(100000, 4, SosParams{}, ViewpointRegion::Head90);
  std::vector<double> horizontal, vertical;
  for (const auto& p : poses) {
    horizontal.push_back(std::hypot(p.position.x, p.position.z));
    vertical.push_back(std::abs(p.position.y));
  }
  std::sort(horizontal.begin(), horizontal.end());
  std::sort(vertical.begin(), vertical.end());
  EXPECT_NEAR(horizontal[90000], 0.30, 0.005);
  EXPECT_NEAR(vertical[90000], 0.085, 0.0015);
}

TEST(Viewpoints, SameSeedSamePoses) {
  const auto a = randomViewpoints(10, 9, SosParams{}, ViewpointRegion::Volume);
  const auto b = randomViewpoints(10, 9, SosParams{}, ViewpointRegion::Volume);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position, b[i].position);
}

}  // namespace
}  // namespace sosvr
