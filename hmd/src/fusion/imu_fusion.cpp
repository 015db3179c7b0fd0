#include "sosvr/hmd/fusion/imu_fusion.hpp"

#include <algorithm>
#include <cmath>

namespace sosvr::hmd {

namespace {

// The rotation taking unit vector a to unit vector b (shortest arc).
glm::dquat rotationBetween(const glm::dvec3& a, const glm::dvec3& b) {
  const double d = glm::dot(a, b);
  if (d < -1.0 + 1e-12) {
    const glm::dvec3 axis = std::abs(a.x) < 0.9 ? glm::normalize(glm::cross(a, {1, 0, 0})) : glm::normalize(glm::cross(a, {0, 1, 0}));
    return glm::angleAxis(M_PI, axis);
  }
  const glm::dvec3 c = glm::cross(a, b);
  return glm::normalize(glm::dquat(1.0 + d, c.x, c.y, c.z));
}

}  // namespace

glm::dquat predictOrientation(const glm::dquat& q, const glm::dvec3& omega, double seconds) {
  const double rate = glm::length(omega);
  if (rate * seconds < 1e-15) return q;
  return glm::normalize(q * glm::angleAxis(rate * seconds, omega / rate));
}

ImuFusion::ImuFusion(ImuFusionSettings settings) : settings_(settings) {}

void ImuFusion::coast(double seconds) {
  if (initialized_ && seconds > 0.0) orientation_ = predictOrientation(orientation_, angularVelocity_, seconds);
}

void ImuFusion::update(const ImuSample& s) {
  const double accelNorm = glm::length(s.accel_m_s2);
  const bool gravityOnly = std::abs(accelNorm - kGravity) < settings_.accel_gate * kGravity;
  if (!initialized_) {
    initialized_ = true;
    firstNs_ = lastNs_ = s.timestamp_ns;
    accelMean_ = s.accel_m_s2;
    // Level from the first sample's gravity (the head frame's up, +y, measured as the specific force).
    if (settings_.initialize_from_accel && gravityOnly)
      orientation_ = rotationBetween(s.accel_m_s2 / accelNorm, {0.0, 1.0, 0.0});
    angularVelocity_ = s.gyro_rad_s - bias_;
    return;
  }
  if (s.timestamp_ns <= lastNs_) return;
  const double dt = (s.timestamp_ns - lastNs_) * 1e-9;
  lastNs_ = s.timestamp_ns;
  angularVelocity_ = s.gyro_rad_s - bias_;
  if (dt > settings_.max_gap_seconds) {  // a gap: nothing is known of the motion in it; restart the rest detector
    restSeconds_ = 0.0;
    accelMean_ = s.accel_m_s2;
    return;
  }

  // Rest detection and bias learning: at rest the gyro reads its bias.
  accelMean_ += (s.accel_m_s2 - accelMean_) * std::min(1.0, dt / 0.2);
  const bool still = glm::length(angularVelocity_) < settings_.rest_gyro_rad_s && gravityOnly &&
                     glm::length(s.accel_m_s2 - accelMean_) < settings_.rest_accel_m_s2;
  if (!still && atRest()) learnedSeconds_ += restSeconds_ - settings_.rest_seconds;
  restSeconds_ = still ? restSeconds_ + dt : 0.0;
  if (atRest()) {
    // A running mean over the rest so far, then a low-pass of time constant τ: the first rest after start-up
    // learns the bias within a fraction of a second, and later rests refine it without forgetting.
    const double learning = restSeconds_ - settings_.rest_seconds + dt;
    bias_ += (s.gyro_rad_s - bias_) * std::min(1.0, dt / std::min(settings_.bias_time_constant_s, learning + learnedSeconds_));
    angularVelocity_ = s.gyro_rad_s - bias_;
  }

  // Tilt correction: turn the estimated up (in the body frame) toward the measured gravity direction.
  glm::dvec3 correction(0.0);
  const glm::dvec3 upInBody = glm::conjugate(orientation_) * glm::dvec3(0.0, 1.0, 0.0);
  if (gravityOnly) {
    const glm::dvec3 measuredUp = s.accel_m_s2 / accelNorm;
    const glm::dvec3 error = glm::cross(measuredUp, upInBody);
    tiltError_ = std::atan2(glm::length(error), glm::dot(measuredUp, upInBody));
    const bool warmingUp = (s.timestamp_ns - firstNs_) * 1e-9 < settings_.startup_seconds;
    correction = error * (warmingUp ? settings_.startup_tilt_gain : settings_.tilt_gain);
  }
  orientation_ = predictOrientation(orientation_, angularVelocity_ + correction, dt);
}

}  // namespace sosvr::hmd
