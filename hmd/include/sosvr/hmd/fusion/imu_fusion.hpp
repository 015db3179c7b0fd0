#pragma once
// 3-DoF orientation from gyro + accelerometer: a complementary filter (gyro integration with a proportional
// correction of tilt toward measured gravity, Mahony-style) plus a gyro-bias estimator that learns the bias whenever
// the device is at rest (Cardboard's approach). See docs/hmd.md for how this compares with OpenHMD's and Monado's
// filters and for the tuning. A plain value type updated with (timestamp_ns, accel, gyro).
#include <cstdint>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sosvr/hmd/drivers/samples.hpp"

namespace sosvr::hmd {

struct ImuFusionSettings {
  double tilt_gain = 0.5;               ///< 1/s: tilt error decays with a 2 s time constant in normal use
  double startup_tilt_gain = 8.0;       ///< 1/s: fast convergence while the filter warms up
  double startup_seconds = 1.5;
  double accel_gate = 0.1;              ///< use the accelerometer only when | |a| − g | < 10% of g
  double rest_gyro_rad_s = 0.04;        ///< at rest: bias-corrected rate under this (2.3 °/s) …
  double rest_accel_m_s2 = 0.25;        ///< … and the accelerometer within this of its recent mean …
  double rest_seconds = 0.5;            ///< … for this long before the bias estimate learns
  double bias_time_constant_s = 1.0;    ///< low-pass of the gyro at rest
  double max_gap_seconds = 0.1;         ///< longer gaps between samples (an unplug) are not integrated
  bool initialize_from_accel = true;    ///< start level from the first sample's gravity (else start at identity)
};

class ImuFusion {
 public:
  explicit ImuFusion(ImuFusionSettings settings = {});

  /// Samples in time order; an older or equal timestamp is ignored.
  void update(const ImuSample& sample);

  bool initialized() const { return initialized_; }
  int64_t lastTimestampNs() const { return lastNs_; }
  /// q_world_head: head (device body) to world.
  const glm::dquat& orientation() const { return orientation_; }
  /// Body-frame angular velocity of the last sample with the bias removed.
  const glm::dvec3& angularVelocity() const { return angularVelocity_; }
  const glm::dvec3& gyroBias() const { return bias_; }
  bool atRest() const { return restSeconds_ >= settings_.rest_seconds; }
  /// Turns the estimate on at the last rate for `seconds`: what a pose source showed while the device was silent,
  /// committed before samples resume after a gap so that the pose does not step back.
  void coast(double seconds);
  /// Angle between the estimated and the measured gravity direction at the last sample (radians), for tests.
  double tiltErrorRad() const { return tiltError_; }
  const ImuFusionSettings& settings() const { return settings_; }

 private:
  ImuFusionSettings settings_;
  bool initialized_ = false;
  int64_t firstNs_ = 0;
  int64_t lastNs_ = 0;
  glm::dquat orientation_{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 angularVelocity_{0.0};
  glm::dvec3 bias_{0.0};
  glm::dvec3 accelMean_{0.0};
  double restSeconds_ = 0.0;
  double learnedSeconds_ = 0.0;  ///< time spent learning the bias so far (sets how fast a new rest may move it)
  double tiltError_ = 0.0;
};

/// The orientation after turning for `seconds` at the body-frame rate `omega` (exact for a constant rate).
glm::dquat predictOrientation(const glm::dquat& q_world_head, const glm::dvec3& omega, double seconds);

}  // namespace sosvr::hmd
