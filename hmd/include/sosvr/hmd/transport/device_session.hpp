#pragma once
// One device kept alive: opens it when it is present, feeds its reports to the driver, notices when it vanishes,
// and opens it again when it returns (possibly at another path: a replug renumbers /dev/hidrawN). Single-threaded
// and clock-free, so tests step it deterministically; DeviceThread runs it live.
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "sosvr/hmd/drivers/driver.hpp"
#include "sosvr/hmd/transport/hid_transport.hpp"

namespace sosvr::hmd {

/// Which device to follow: a path, or a VID/PID (0 = any). After the first open the session also remembers the
/// device's VID/PID and serial, so that a device that comes back at a new path is found again.
struct DeviceMatch {
  std::string path;
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
};

struct DeviceSessionStats {
  uint64_t opens = 0;
  uint64_t disconnects = 0;
  uint64_t reports = 0;
  uint64_t timeouts = 0;
  uint64_t absent_in_a_row = 0;  ///< steps since the device was last there (0 while connected)
  bool connected = false;
  std::string last_error;  ///< the last open or I/O failure, for status displays
};

class DeviceSession {
 public:
  DeviceSession(HidTransport& transport, DeviceMatch match, std::unique_ptr<Driver> driver, SampleSink& sink);

  enum class Step {
    Report,        ///< a report was read and handed to the driver
    Idle,          ///< connected, nothing arrived in time
    Absent,        ///< not connected (vanished, or not there yet): wait for hotplug or poll again
    Ended,         ///< a replay is over
  };
  /// One step: when closed, one attempt to find and open the device; when open, one read of up to `timeoutMs`.
  /// Throws HidError(PermissionDenied) — a setup problem that retrying cannot fix.
  Step step(int timeoutMs);

  bool connected() const { return device_ != nullptr; }
  const DeviceSessionStats& stats() const { return stats_; }
  const Driver& driver() const { return *driver_; }
  /// The device now open (connected() only).
  const HidDeviceInfo& device() const { return device_->info(); }

 private:
  bool tryOpen();
  void close(const std::string& why);

  HidTransport& transport_;
  DeviceMatch match_;
  std::string serial_;
  std::unique_ptr<Driver> driver_;
  SampleSink& sink_;
  std::unique_ptr<HidDevice> device_;
  DeviceSessionStats stats_;
};

/// One step of a session over a replay played as fast as possible; false when the replay is over: its end, or a
/// device that did not come back (absent for several steps in a row: a replay has no later time to wait for).
bool stepReplay(DeviceSession& session);

/// Runs a DeviceSession on its own thread. Stopping never waits longer than one read timeout (100 ms): no device
/// state, unplugged or stalled, can block exit.
class DeviceThread {
 public:
  explicit DeviceThread(std::unique_ptr<DeviceSession> session);
  ~DeviceThread();
  DeviceThread(const DeviceThread&) = delete;
  DeviceThread& operator=(const DeviceThread&) = delete;

  void stop();
  DeviceSessionStats stats() const;
  DriverStats driverStats() const;
  /// A fatal error that stopped the thread (a permission problem), empty otherwise.
  std::string fatalError() const;
  bool running() const { return !finished_; }

 private:
  void run();

  std::unique_ptr<DeviceSession> session_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> finished_{false};
  DeviceSessionStats stats_;
  DriverStats driverStats_;
  std::string fatal_;
  std::thread thread_;
};

}  // namespace sosvr::hmd
