#pragma once
// A device driver turns input reports into samples: a pure packet parser (rift_packet, vive_packet, tracker_packet,
// watchman_packet) plus the stateful part here (configuration at open, keep-alives, sequence and timestamp
// tracking). Drivers hold no thread and no handle; DeviceSession calls them.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sosvr/hmd/drivers/samples.hpp"
#include "sosvr/hmd/transport/hid_transport.hpp"

namespace sosvr::hmd {

/// Where samples go. Called on the device's thread.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void onImuSample(const ImuSample&) {}
  virtual void onTrackerSample(const TrackerSample&) {}
};

struct DriverStats {
  uint64_t reports = 0;          ///< reports of the driver's kind, decoded
  uint64_t samples = 0;          ///< samples delivered
  uint64_t dropped_samples = 0;  ///< gaps in the device's sample count or sequence
  uint64_t malformed = 0;        ///< reports of the driver's id that failed to parse
  uint64_t other_reports = 0;    ///< reports with another id (ignored)
  std::string last_error;
  std::string calibration;       ///< where the SI scales came from, one line, set at open (empty: fixed by the format)
};

class Driver {
 public:
  virtual ~Driver() = default;
  virtual std::string_view name() const = 0;
  /// After each (re)open: configure the device and forget sequence and clock state. Throws HidError.
  virtual void onOpen(HidDevice& device, int64_t hostNs) = 0;
  /// One input report as read.
  virtual void onReport(std::span<const uint8_t> report, int64_t receivedHostNs, SampleSink& sink) = 0;
  /// Between reads, at least once per read timeout: periodic work (keep-alives).
  virtual void onTick(HidDevice& device, int64_t hostNs) { (void)device, (void)hostNs; }
  const DriverStats& stats() const { return stats_; }

 protected:
  DriverStats stats_;
};

/// "rift", "vive", "tracker" or "watchman"; throws sosvr::Error naming the choices otherwise.
std::unique_ptr<Driver> makeDriver(std::string_view name);
std::vector<std::string> driverNames();
/// "rift, vive, tracker or watchman", for messages.
std::string driverChoices();

/// Whether `report` is one the named driver decodes (its id, size and fields): how a capture's device is recognised.
bool driverAcceptsReport(std::string_view driver, std::span<const uint8_t> report);

/// A supported device model.
struct KnownDevice {
  uint16_t vendor_id;
  uint16_t product_id;
  const char* model;
  const char* driver;
};
std::span<const KnownDevice> knownDevices();
const KnownDevice* findKnownDevice(uint16_t vendorId, uint16_t productId);

}  // namespace sosvr::hmd
