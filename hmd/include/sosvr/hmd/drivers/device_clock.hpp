#pragma once
// Device timestamps: unwrapping counters that wrap (the Rift's 32-bit µs, the Vive's 32-bit 48 MHz ticks) into
// int64 nanoseconds, and mapping the device clock onto the host's steady clock.
#include <cstdint>

namespace sosvr::hmd {

/// Turns a wrapping tick counter into a monotonic int64 nanosecond time (the first tick read sets the origin).
class TickUnwrapper {
 public:
  TickUnwrapper(int bits, double nanosecondsPerTick) : bits_(bits), nsPerTick_(nanosecondsPerTick) {}
  void reset() { have_ = false; }
  int64_t unwrapNs(uint64_t ticks);

 private:
  int bits_;
  double nsPerTick_;
  bool have_ = false;
  uint64_t last_ = 0;
  int64_t total_ = 0;
};

/// Maps device time to host time. A report arrives after it was sampled, so host − device is an upper bound of the
/// clock offset plus transport latency: the mapper keeps the smallest one seen and lets it rise no faster than
/// 100 ppm of elapsed time, which follows crystal drift without following latency spikes. An offset more than 10 s
/// from the current one is a discontinuity (a device clock that restarted, or a corrupt timestamp): the mapper
/// starts over from it instead of being held at an absurd offset.
class DeviceClockMapper {
 public:
  void reset() { have_ = false; }
  /// `deviceNs` of a sample that arrived at `receivedHostNs`; returns its time on the host clock.
  int64_t toHostNs(int64_t deviceNs, int64_t receivedHostNs);

 private:
  bool have_ = false;
  int64_t offsetNs_ = 0;
  int64_t lastReceivedNs_ = 0;
};

}  // namespace sosvr::hmd
