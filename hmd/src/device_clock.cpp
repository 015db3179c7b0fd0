#include "sosvr/hmd/device_clock.hpp"

#include <algorithm>
#include <cmath>

namespace sosvr::hmd {

int64_t TickUnwrapper::unwrapNs(uint64_t ticks) {
  const uint64_t mask = bits_ >= 64 ? ~uint64_t{0} : ((uint64_t{1} << bits_) - 1);
  ticks &= mask;
  if (!have_) {
    have_ = true;
    total_ = static_cast<int64_t>(ticks);
  } else {
    total_ += static_cast<int64_t>((ticks - last_) & mask);
  }
  last_ = ticks;
  return std::llround(static_cast<double>(total_) * nsPerTick_);
}

int64_t DeviceClockMapper::toHostNs(int64_t deviceNs, int64_t receivedHostNs) {
  const int64_t candidate = receivedHostNs - deviceNs;
  if (!have_) {
    have_ = true;
    offsetNs_ = candidate;
  } else if (candidate < offsetNs_) {
    offsetNs_ = candidate;
  } else {
    const int64_t allowedRise = std::max<int64_t>(0, receivedHostNs - lastReceivedNs_) / 10'000;  // 100 ppm
    offsetNs_ += std::min(candidate - offsetNs_, allowedRise);
  }
  lastReceivedNs_ = receivedHostNs;
  return deviceNs + offsetNs_;
}

}  // namespace sosvr::hmd
