// Pose input: quaternions in x, y, z, w order; bad values rejected with a clear message.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/pose.hpp"

namespace sosvr {
namespace {

TEST(Pose, QuaternionComponentsAreInOpenXrOrder) {
  const glm::dquat q = quatFromXyzw(0.1, 0.2, 0.3, 0.9);
  EXPECT_EQ(q.x, 0.1);
  EXPECT_EQ(q.y, 0.2);
  EXPECT_EQ(q.z, 0.3);
  EXPECT_EQ(q.w, 0.9);
}

TEST(Pose, ParsesSevenNumbersAndNormalizesNearlyUnitQuaternions) {
  const Pose p = parsePose("0.1,-0.2,0.3,0,0,0,1.001");
  EXPECT_EQ(p.position, glm::dvec3(0.1, -0.2, 0.3));
  EXPECT_DOUBLE_EQ(p.orientation.w, 1.0);
}

TEST(Pose, RejectsBadPosesWithAMessage) {
  auto message = [](const char* text) {
    try {
      parsePose(text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("0,0,0,0,0,0,0").find("quaternion is zero"), std::string::npos);
  EXPECT_NE(message("nan,0,0,0,0,0,1").find("position is not finite"), std::string::npos);
  EXPECT_NE(message("0,0,0,0,0,inf,1").find("not finite"), std::string::npos);
  EXPECT_NE(message("0,0,0,0,0,0,2").find("not close to 1"), std::string::npos);
  EXPECT_NE(message("0,0,0,0,0,1").find("expected px,py,pz,qx,qy,qz,qw"), std::string::npos);
  EXPECT_NE(message("0,0,0,0,0,0,1,5").find("trailing"), std::string::npos);
  EXPECT_NE(message("a,0,0,0,0,0,1").find("'a,0,0,0,0,0,1'"), std::string::npos);
}

}  // namespace
}  // namespace sosvr
