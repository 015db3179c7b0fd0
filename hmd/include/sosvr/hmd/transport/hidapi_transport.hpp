#pragma once
// Live HID devices through hidapi: the hidraw backend by default, the libusb backend when built with
// -DSOSVR_HIDAPI_BACKEND=libusb (systems where /dev/hidraw* is not reachable, as on Android).
#include "sosvr/hmd/transport/hid_transport.hpp"

namespace sosvr::hmd {

/// The udev rules file shipped with sosvr that grants access to the supported devices.
inline constexpr const char* kUdevRulesFile = "udev/70-sosvr-hmd.rules";

class HidapiTransport : public HidTransport {
 public:
  HidapiTransport();  ///< hid_init; throws HidError(Io) when hidapi cannot start
  ~HidapiTransport() override;
  HidapiTransport(const HidapiTransport&) = delete;
  HidapiTransport& operator=(const HidapiTransport&) = delete;

  std::vector<HidDeviceInfo> enumerate(uint16_t vendorId = 0, uint16_t productId = 0) override;
  using HidTransport::open;
  /// A path that exists but cannot be opened for lack of permission throws HidError(PermissionDenied) with a message
  /// naming the udev rules file to install.
  std::unique_ptr<HidDevice> open(const std::string& path) override;

  static const char* backendName();
};

}  // namespace sosvr::hmd
