#include "sosvr/hmd/transport/device_session.hpp"

#include <array>

#include "sosvr/hmd/transport/usb_hotplug.hpp"

namespace sosvr::hmd {

namespace {
constexpr int kReadTimeoutMs = 100;
constexpr auto kPollInterval = std::chrono::milliseconds(500);
}  // namespace

DeviceSession::DeviceSession(HidTransport& transport, DeviceMatch match, std::unique_ptr<Driver> driver, SampleSink& sink)
    : transport_(transport), match_(std::move(match)), driver_(std::move(driver)), sink_(sink) {}

bool DeviceSession::tryOpen() {
  std::string path;
  for (const HidDeviceInfo& d : transport_.enumerate(match_.vendor_id, match_.product_id)) {
    // The asked path — and, once opened, only while it still holds the same device (a replug can renumber).
    const bool sameIds = d.vendor_id == match_.vendor_id && d.product_id == match_.product_id;
    if (!match_.path.empty() && d.path == match_.path && (stats_.opens == 0 || sameIds)) {
      path = d.path;
      break;
    }
    // By VID/PID, or a device we had before that came back elsewhere (same ids and serial).
    const bool remembered = stats_.opens > 0 && sameIds && d.serial == serial_;
    if ((match_.path.empty() || remembered) && path.empty()) path = d.path;
  }
  if (path.empty()) return false;
  try {
    device_ = transport_.open(path);
    driver_->onOpen(*device_, transport_.nowNs());
  } catch (const HidError& e) {
    device_.reset();
    stats_.last_error = e.what();
    if (e.kind() == HidError::Kind::PermissionDenied) throw;
    return false;
  }
  const HidDeviceInfo& info = device_->info();
  match_.vendor_id = info.vendor_id;
  match_.product_id = info.product_id;
  serial_ = info.serial;
  ++stats_.opens;
  stats_.connected = true;
  return true;
}

void DeviceSession::close(const std::string& why) {
  device_.reset();
  stats_.connected = false;
  ++stats_.disconnects;
  stats_.last_error = why;
}

DeviceSession::Step DeviceSession::step(int timeoutMs) {
  if (!device_ && !tryOpen()) {
    ++stats_.absent_in_a_row;
    return Step::Absent;
  }
  stats_.absent_in_a_row = 0;
  std::array<uint8_t, 1024> buffer{};
  const ReadResult r = device_->read(buffer, timeoutMs);
  try {
    driver_->onTick(*device_, r.host_time_ns);
  } catch (const HidError& e) {
    // A failed keep-alive means the device is going; the next read says so.
    stats_.last_error = e.what();
  }
  switch (r.status) {
    case ReadStatus::Report:
      ++stats_.reports;
      driver_->onReport(std::span(buffer).first(r.size), r.host_time_ns, sink_);
      return Step::Report;
    case ReadStatus::Timeout:
      ++stats_.timeouts;
      return Step::Idle;
    case ReadStatus::Disconnected:
      close(device_->info().path + " disconnected");
      return Step::Absent;
    case ReadStatus::Ended:
      return Step::Ended;
  }
  return Step::Idle;
}

bool stepReplay(DeviceSession& session) {
  const DeviceSession::Step step = session.step(0);
  return step != DeviceSession::Step::Ended && session.stats().absent_in_a_row < 3;
}

DeviceThread::DeviceThread(std::unique_ptr<DeviceSession> session) : session_(std::move(session)) {
  thread_ = std::thread([this] { run(); });
}

DeviceThread::~DeviceThread() { stop(); }

void DeviceThread::stop() {
  stopping_ = true;
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void DeviceThread::run() {
  // Hotplug through libusb where the system offers it (a udev-backed libusb); polling otherwise.
  std::unique_ptr<UsbHotplug> hotplug;
  bool hotplugTried = false;
  while (!stopping_) {
    DeviceSession::Step step;
    try {
      step = session_->step(kReadTimeoutMs);
    } catch (const std::exception& e) {
      std::lock_guard lock(mutex_);
      fatal_ = e.what();
      break;
    }
    {
      std::lock_guard lock(mutex_);
      stats_ = session_->stats();
      driverStats_ = session_->driver().stats();
    }
    if (step == DeviceSession::Step::Ended) break;
    if (step == DeviceSession::Step::Absent) {
      if (!hotplugTried) {
        hotplugTried = true;
        hotplug = UsbHotplug::tryCreate();
      }
      if (hotplug) {
        hotplug->waitForArrival(kPollInterval, stopping_);
      } else {
        std::unique_lock lock(mutex_);
        wake_.wait_for(lock, kPollInterval, [this] { return stopping_.load(); });
      }
    }
  }
  finished_ = true;
}

DeviceSessionStats DeviceThread::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

DriverStats DeviceThread::driverStats() const {
  std::lock_guard lock(mutex_);
  return driverStats_;
}

std::string DeviceThread::fatalError() const {
  std::lock_guard lock(mutex_);
  return fatal_;
}

}  // namespace sosvr::hmd
