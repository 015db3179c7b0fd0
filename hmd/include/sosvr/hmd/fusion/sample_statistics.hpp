#pragma once
// A SampleSink that counts IMU samples and averages them on their way to another sink: a capture's sample rate (from
// the samples' own timestamps) and its mean acceleration and rate of turn, in SI units after calibration.
#include <cstdint>

#include <glm/vec3.hpp>

#include "sosvr/hmd/drivers/driver.hpp"

namespace sosvr::hmd {

class ImuSampleStatistics : public SampleSink {
 public:
  explicit ImuSampleStatistics(SampleSink& next) : next_(next) {}

  void onImuSample(const ImuSample& s) override;
  void onTrackerSample(const TrackerSample& s) override { next_.onTrackerSample(s); }

  uint64_t count() const { return count_; }
  /// Samples per second over the span of their timestamps (0 with fewer than two).
  double rateHz() const;
  glm::dvec3 meanAccel() const { return count_ ? accelSum_ / static_cast<double>(count_) : glm::dvec3(0.0); }
  glm::dvec3 meanGyro() const { return count_ ? gyroSum_ / static_cast<double>(count_) : glm::dvec3(0.0); }

 private:
  SampleSink& next_;
  uint64_t count_ = 0;
  int64_t firstNs_ = 0, lastNs_ = 0;
  glm::dvec3 accelSum_{0.0}, gyroSum_{0.0};
};

}  // namespace sosvr::hmd
