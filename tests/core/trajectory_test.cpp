// Trajectory CSV: the DESIGN.md columns, optional names, and line-numbered errors.
#include <gtest/gtest.h>

#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/error.hpp"

namespace sosvr {
namespace {

std::vector<TrajectorySample> parse(const std::string& text) {
  return parseTrajectoryCsv(std::as_bytes(std::span(text.data(), text.size())), "traj.csv");
}

std::string error(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Trajectory, ParsesTheDesignColumnsInAnyOrderWithNames) {
  const auto s = parse("t,px,py,pz,qx,qy,qz,qw\n0,0.1,0.2,0.3,0,0,0,1\n0.011,0,0,0,0,0.7071068,0,0.7071068\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].pose.position, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_NEAR(s[1].pose.orientation.y, 0.70710678, 1e-7);
  const auto named = parse("name,qw,qx,qy,qz,px,py,pz,t\r\nfront,1,0,0,0,1,2,3,0.5\r\n");
  ASSERT_EQ(named.size(), 1u);
  EXPECT_EQ(named[0].name, "front");
  EXPECT_EQ(named[0].t, 0.5);
  EXPECT_EQ(named[0].pose.position, glm::dvec3(1, 2, 3));
}

TEST(Trajectory, FormatsAndReparsesExactly) {
  std::vector<TrajectorySample> in = {{"a", 0.0, {glm::dvec3(0.1, 1e-17, -3.25), glm::dquat(0.6, 0.0, 0.8, 0.0)}},
                                      {"b", 1.0 / 90.0, {}}};
  const auto out = parse(formatTrajectoryCsv(in, true));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].pose.position, in[0].pose.position);
  EXPECT_EQ(out[1].t, in[1].t);
  EXPECT_EQ(out[0].name, "a");
}

// sosvr view's screenshots carry the eye camera they were taken with, so render --trajectory reproduces them.
TEST(Trajectory, CameraColumnsRoundTripAndAreValidated) {
  TrajectorySample shot;
  shot.pose = Pose{glm::dvec3(0.01, 0.02, -0.03), glm::dquat(0.6, 0.0, 0.8, 0.0)};
  shot.camera = TrajectoryCamera{Fov{-0.9, 0.8, 0.7, -0.6}, 320, 240};
  const std::string text = formatTrajectoryCsv({shot}, false);
  EXPECT_EQ(text.substr(0, text.find('\n')), "t,px,py,pz,qx,qy,qz,qw,fov_left,fov_right,fov_up,fov_down,width,height");
  const auto back = parse(text);
  ASSERT_EQ(back.size(), 1u);
  ASSERT_TRUE(back[0].camera.has_value());
  EXPECT_NEAR(back[0].camera->fov.angleLeft, -0.9, 1e-15);
  EXPECT_NEAR(back[0].camera->fov.angleDown, -0.6, 1e-15);
  EXPECT_EQ(back[0].camera->width, 320);
  EXPECT_EQ(back[0].camera->height, 240);
  EXPECT_FALSE(parse("t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n")[0].camera.has_value());
  // A camera on some rows only is written without the columns.
  EXPECT_EQ(formatTrajectoryCsv({shot, TrajectorySample{}}, false).find("fov_left"), std::string::npos);

  const std::string head = "t,px,py,pz,qx,qy,qz,qw,fov_left,fov_right,fov_up,fov_down,width,height\n0,0,0,0,0,0,0,1,";
  EXPECT_NE(error("t,px,py,pz,qx,qy,qz,qw,fov_left,width\n").find("camera columns come together"), std::string::npos);
  EXPECT_NE(error(head + "-45,45,45,-45,320.5,240\n").find("traj.csv:2: column width: "), std::string::npos);
  EXPECT_NE(error(head + "-45,45,45,-45,0,240\n").find("column width"), std::string::npos);
  EXPECT_NE(error(head + "45,-45,45,-45,320,240\n").find("traj.csv:2: "), std::string::npos);  // left > right
  EXPECT_NE(error(head + "-45,45,95,-45,320,240\n").find("traj.csv:2: "), std::string::npos);  // beyond 90°
  EXPECT_EQ(parse(head + "-45,45,45,-45,320,240\n").size(), 1u);
}

TEST(Trajectory, RejectsBadInputNamingTheLine) {
  EXPECT_EQ(error(""), "traj.csv: empty trajectory (no header line)");
  EXPECT_NE(error("t,px,py,pz,qx,qy,qz\n").find("traj.csv:1: header lacks column qw"), std::string::npos);
  EXPECT_NE(error("t,px,py,pz,qx,qy,qz,qw,speed\n").find("unknown column 'speed'"), std::string::npos);
  EXPECT_NE(error("t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n1,0,0,0,0,0,1\n").find("traj.csv:3: 7 fields"),
            std::string::npos);
  EXPECT_NE(error("t,px,py,pz,qx,qy,qz,qw\n0,nan,0,0,0,0,0,1\n").find("traj.csv:2: column px"), std::string::npos);
  EXPECT_NE(error("t,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,0\n").find("traj.csv:2: invalid pose: quaternion is zero"),
            std::string::npos);
  EXPECT_NE(error("t,px,py,pz,qx,qy,qz,qw\n1,0,0,0,0,0,0,1\n0,0,0,0,0,0,0,1\n").find("traj.csv:3: time goes backwards"),
            std::string::npos);
}

}  // namespace
}  // namespace sosvr
