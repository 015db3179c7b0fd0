#pragma once
// What drivers deliver: timestamped IMU samples and 6-DoF tracker poses, in SI units and the device's body frame
// (x right, y up, z backward, as DESIGN.md's head frame). Timestamps are int64 nanoseconds and say so in their name.
#include <cstdint>

#include <glm/vec3.hpp>

#include "sosvr/core/geometry/pose.hpp"

namespace sosvr::hmd {

/// Standard gravity, m/s²: what accelerometer ranges in g are scaled by, and what the fusion expects at rest.
inline constexpr double kGravity = 9.80665;

/// One accelerometer + gyroscope reading.
struct ImuSample {
  int64_t timestamp_ns = 0;  ///< host clock (see DeviceClockMapper); device clock inside a parser's output
  glm::dvec3 accel_m_s2{0.0};
  glm::dvec3 gyro_rad_s{0.0};
};

/// One pose report of a 6-DoF tracker (T_world_device).
struct TrackerSample {
  int64_t timestamp_ns = 0;
  Pose pose;
  bool position_valid = true;
  bool orientation_valid = true;
};

}  // namespace sosvr::hmd
