#include "sosvr/hmd/drivers/device_clock.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sosvr::hmd {

namespace {

// Device timestamps come from reports, so they can be anything: sums and differences saturate instead of overflowing
// (fuzz_hid_reports found 3000000 − (−9.2e18)).
constexpr int64_t kMax = std::numeric_limits<int64_t>::max(), kMin = std::numeric_limits<int64_t>::min();

int64_t saturatingAdd(int64_t a, int64_t b) {
  int64_t r = 0;
  return __builtin_add_overflow(a, b, &r) ? (b > 0 ? kMax : kMin) : r;
}

int64_t saturatingSub(int64_t a, int64_t b) {
  int64_t r = 0;
  return __builtin_sub_overflow(a, b, &r) ? (b < 0 ? kMax : kMin) : r;
}

}  // namespace

int64_t TickUnwrapper::unwrapNs(uint64_t ticks) {
  const uint64_t mask = bits_ >= 64 ? ~uint64_t{0} : ((uint64_t{1} << bits_) - 1);
  ticks &= mask;
  if (!have_) {
    have_ = true;
    total_ = static_cast<int64_t>(ticks);
  } else {
    // Below 64 bits the step is positive and fits; a 64-bit counter's step is read as signed (it may go back).
    total_ = saturatingAdd(total_, static_cast<int64_t>((ticks - last_) & mask));
  }
  last_ = ticks;
  // Clamped: llround of a value beyond int64 is undefined, and a garbage clock rate or tick count must not be.
  return std::llround(std::clamp(static_cast<double>(total_) * nsPerTick_, -9.2e18, 9.2e18));
}

int64_t DeviceClockMapper::toHostNs(int64_t deviceNs, int64_t receivedHostNs) {
  constexpr int64_t kDiscontinuityNs = 10'000'000'000;
  const int64_t candidate = saturatingSub(receivedHostNs, deviceNs);
  const int64_t jump = saturatingSub(candidate, offsetNs_);
  if (!have_ || jump > kDiscontinuityNs || jump < -kDiscontinuityNs) {
    have_ = true;
    offsetNs_ = candidate;
  } else if (candidate < offsetNs_) {
    offsetNs_ = candidate;
  } else {
    const int64_t allowedRise = std::max<int64_t>(0, saturatingSub(receivedHostNs, lastReceivedNs_)) / 10'000;  // 100 ppm
    offsetNs_ = saturatingAdd(offsetNs_, std::min(jump, allowedRise));
  }
  lastReceivedNs_ = receivedHostNs;
  return saturatingAdd(deviceNs, offsetNs_);
}

}  // namespace sosvr::hmd
