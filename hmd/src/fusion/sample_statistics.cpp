#include "sosvr/hmd/fusion/sample_statistics.hpp"

namespace sosvr::hmd {

void ImuSampleStatistics::onImuSample(const ImuSample& s) {
  if (count_ == 0) firstNs_ = s.timestamp_ns;
  lastNs_ = s.timestamp_ns;
  ++count_;
  accelSum_ += s.accel_m_s2;
  gyroSum_ += s.gyro_rad_s;
  next_.onImuSample(s);
}

double ImuSampleStatistics::rateHz() const {
  if (count_ < 2 || lastNs_ <= firstNs_) return 0.0;
  return static_cast<double>(count_ - 1) * 1e9 / static_cast<double>(lastNs_ - firstNs_);
}

}  // namespace sosvr::hmd
