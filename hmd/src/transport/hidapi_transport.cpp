#include "sosvr/hmd/transport/hidapi_transport.hpp"

#include <cerrno>
#include <cstring>
#include <mutex>

#include <hidapi.h>
#include <unistd.h>

namespace sosvr::hmd {

namespace {

std::mutex initMutex;
int initCount = 0;  // hid_init/hid_exit are process-wide; transports share them

std::string narrow(const wchar_t* text) {
  std::string out;
  if (!text) return out;
  for (; *text; ++text) out += (*text < 0x80) ? static_cast<char>(*text) : '?';
  return out;
}

class HidapiDevice : public HidDevice {
 public:
  HidapiDevice(hid_device* handle, HidDeviceInfo info) : handle_(handle), info_(std::move(info)) {}
  ~HidapiDevice() override { hid_close(handle_); }
  HidapiDevice(const HidapiDevice&) = delete;
  HidapiDevice& operator=(const HidapiDevice&) = delete;

  const HidDeviceInfo& info() const override { return info_; }

  ReadResult read(std::span<uint8_t> buffer, int timeoutMs) override {
    const int n = hid_read_timeout(handle_, buffer.data(), buffer.size(), timeoutMs);
    const int64_t now = steadyNowNs();
    if (n < 0) return {ReadStatus::Disconnected, 0, now};  // hidraw: poll() reported HUP/ERR, the device is gone
    if (n == 0) return {ReadStatus::Timeout, 0, now};
    return {ReadStatus::Report, static_cast<size_t>(n), now};
  }

  size_t getFeatureReport(std::span<uint8_t> buffer) override {
    const int n = hid_get_feature_report(handle_, buffer.data(), buffer.size());
    if (n < 0) throw HidError(HidError::Kind::Io, info_.path + ": feature report " + std::to_string(buffer[0]) + ": " + lastError());
    return static_cast<size_t>(n);
  }

  void sendFeatureReport(std::span<const uint8_t> report) override {
    if (hid_send_feature_report(handle_, report.data(), report.size()) < 0)
      throw HidError(HidError::Kind::Io, info_.path + ": sending feature report " + std::to_string(report[0]) + ": " + lastError());
  }

 private:
  std::string lastError() const {
    const std::string text = narrow(hid_error(handle_));
    return text.empty() ? "failed" : text;
  }
  hid_device* handle_;
  HidDeviceInfo info_;
};

HidDeviceInfo toInfo(const hid_device_info& d) {
  HidDeviceInfo info;
  info.path = d.path ? d.path : "";
  info.vendor_id = d.vendor_id;
  info.product_id = d.product_id;
  info.manufacturer = narrow(d.manufacturer_string);
  info.product = narrow(d.product_string);
  info.serial = narrow(d.serial_number);
  info.interface_number = d.interface_number;
  info.usage_page = d.usage_page;
  info.usage = d.usage;
  return info;
}

}  // namespace

HidapiTransport::HidapiTransport() {
  std::lock_guard lock(initMutex);
  if (initCount == 0 && hid_init() != 0) throw HidError(HidError::Kind::Io, "hidapi could not start (hid_init failed)");
  ++initCount;
}

HidapiTransport::~HidapiTransport() {
  std::lock_guard lock(initMutex);
  if (--initCount == 0) hid_exit();
}

const char* HidapiTransport::backendName() { return SOSVR_HIDAPI_BACKEND_NAME; }

std::vector<HidDeviceInfo> HidapiTransport::enumerate(uint16_t vendorId, uint16_t productId) {
  // Enumerate everything and filter here: hidapi's own VID/PID filter compares ids parsed from the hid parent's
  // uevent, which misses devices whose ids it does read correctly from the USB parent (seen under umockdev).
  std::vector<HidDeviceInfo> found;
  hid_device_info* list = hid_enumerate(0, 0);
  for (const hid_device_info* d = list; d; d = d->next)
    if ((vendorId == 0 || d->vendor_id == vendorId) && (productId == 0 || d->product_id == productId)) found.push_back(toInfo(*d));
  hid_free_enumeration(list);
  return found;
}

std::unique_ptr<HidDevice> HidapiTransport::open(const std::string& path) {
  HidDeviceInfo info;
  bool listed = false;
  for (const HidDeviceInfo& d : enumerate())
    if (d.path == path) {
      info = d;
      listed = true;
      break;
    }
  errno = 0;
  hid_device* handle = hid_open_path(path.c_str());
  const int openErrno = errno;
  if (!handle) {
    // hidraw fails with EACCES when no udev rule gives this user the node; say how to fix it.
    if (openErrno == EACCES || openErrno == EPERM || (path.starts_with("/dev/") && ::access(path.c_str(), F_OK) == 0 &&
                                                      ::access(path.c_str(), R_OK | W_OK) != 0))
      throw HidError(HidError::Kind::PermissionDenied,
                     "cannot open " + path + (listed ? " (" + vidPidText(info.vendor_id, info.product_id) + ")" : "") +
                         ": permission denied; install " + kUdevRulesFile +
                         " (sudo cp udev/70-sosvr-hmd.rules /etc/udev/rules.d/ && sudo udevadm control --reload && "
                         "sudo udevadm trigger), then replug the device");
    if (!listed) throw HidError(HidError::Kind::NotFound, "no HID device at " + path);
    throw HidError(HidError::Kind::Io, "cannot open " + path + ": " + (openErrno ? std::strerror(openErrno) : "hidapi failed"));
  }
  if (!listed) info.path = path;
  return std::make_unique<HidapiDevice>(handle, std::move(info));
}

}  // namespace sosvr::hmd
