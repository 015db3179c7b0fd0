#pragma once
// HID access behind a small interface (as Monado's os_hid): enumerate, open by path or VID/PID, read one input
// report with a timeout, get and send feature reports. Implementations: hidapi (live devices), a replay of a
// capture file, and a recording decorator. Drivers only see this interface, so tests replay recorded reports.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sosvr/core/error.hpp"

namespace sosvr::hmd {

/// What enumeration tells about one HID interface.
struct HidDeviceInfo {
  std::string path;  ///< hidraw: /dev/hidrawN; libusb backend: bus-port:interface
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  std::string manufacturer;
  std::string product;
  std::string serial;
  int interface_number = -1;
  uint16_t usage_page = 0;
  uint16_t usage = 0;
};

/// "2833:0021" — how devices are named in messages.
std::string vidPidText(uint16_t vendorId, uint16_t productId);

enum class ReadStatus {
  Report,        ///< `size` bytes of one input report (report id first) are in the buffer
  Timeout,       ///< nothing arrived in time
  Disconnected,  ///< the device is gone; close it and reopen when it returns
  Ended,         ///< a replay has no more reports
};

struct ReadResult {
  ReadStatus status = ReadStatus::Timeout;
  size_t size = 0;
  int64_t host_time_ns = 0;  ///< when the report arrived, on the host's steady clock (a replay: the recorded time)
};

/// Runtime HID failures. `kind` lets callers tell a missing permission (a setup problem with a fix to show) from a
/// device that went away (reconnect later).
class HidError : public Error {
 public:
  enum class Kind { NotFound, PermissionDenied, Disconnected, Io };
  HidError(Kind kind, const std::string& message) : Error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

/// One open HID interface. Not thread-safe: one thread reads and writes it.
class HidDevice {
 public:
  virtual ~HidDevice() = default;
  virtual const HidDeviceInfo& info() const = 0;
  /// Waits up to `timeoutMs` (−1: block) for one input report. A report longer than the buffer is cut to it.
  virtual ReadResult read(std::span<uint8_t> buffer, int timeoutMs) = 0;
  /// `buffer[0]` holds the report id on entry; returns the report's length, id included. Throws HidError.
  virtual size_t getFeatureReport(std::span<uint8_t> buffer) = 0;
  /// Sends a feature report (id first). Throws HidError.
  virtual void sendFeatureReport(std::span<const uint8_t> report) = 0;
};

/// A way to reach HID devices.
class HidTransport {
 public:
  virtual ~HidTransport() = default;
  /// Devices present now; 0 matches any vendor or product.
  virtual std::vector<HidDeviceInfo> enumerate(uint16_t vendorId = 0, uint16_t productId = 0) = 0;
  /// Throws HidError (NotFound, PermissionDenied, Io).
  virtual std::unique_ptr<HidDevice> open(const std::string& path) = 0;
  /// The first enumerated interface with this VID/PID; throws HidError(NotFound) when there is none.
  std::unique_ptr<HidDevice> open(uint16_t vendorId, uint16_t productId);
  /// Now, on the clock of ReadResult::host_time_ns (a replay's own capture clock).
  virtual int64_t nowNs() const;
};

/// The host's steady clock in nanoseconds (the time base of ReadResult::host_time_ns).
int64_t steadyNowNs();

}  // namespace sosvr::hmd
