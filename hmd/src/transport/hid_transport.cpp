#include "sosvr/hmd/transport/hid_transport.hpp"

#include <chrono>
#include <cstdio>

namespace sosvr::hmd {

std::string vidPidText(uint16_t vendorId, uint16_t productId) {
  char text[16];
  std::snprintf(text, sizeof text, "%04x:%04x", vendorId, productId);
  return text;
}

std::unique_ptr<HidDevice> HidTransport::open(uint16_t vendorId, uint16_t productId) {
  const auto found = enumerate(vendorId, productId);
  if (found.empty()) throw HidError(HidError::Kind::NotFound, "no HID device " + vidPidText(vendorId, productId) + " is connected");
  return open(found.front().path);
}

int64_t HidTransport::nowNs() const { return steadyNowNs(); }

int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace sosvr::hmd
