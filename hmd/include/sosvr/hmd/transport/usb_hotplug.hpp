#pragma once
// USB arrival notifications through libusb's hotplug API, so a replugged headset is reopened at once instead of at
// the next poll. Where libusb has no hotplug support (no udev, a container) tryCreate returns null and callers poll.
#include <atomic>
#include <chrono>
#include <memory>

namespace sosvr::hmd {

class UsbHotplug {
 public:
  /// Null when libusb cannot start or has no hotplug capability here.
  static std::unique_ptr<UsbHotplug> tryCreate();
  virtual ~UsbHotplug() = default;
  /// Returns early (true) when a USB device arrived, else after `timeout`; also returns when `stop` becomes true.
  virtual bool waitForArrival(std::chrono::milliseconds timeout, const std::atomic<bool>& stop) = 0;
};

}  // namespace sosvr::hmd
