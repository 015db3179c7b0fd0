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
