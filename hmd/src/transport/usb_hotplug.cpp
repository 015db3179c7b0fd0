#include "sosvr/hmd/transport/usb_hotplug.hpp"

#include <libusb.h>

namespace sosvr::hmd {

namespace {

class LibusbHotplug : public UsbHotplug {
 public:
  ~LibusbHotplug() override {
    if (handle_) libusb_hotplug_deregister_callback(context_, handle_);
    if (context_) libusb_exit(context_);
  }

  bool start() {
    if (libusb_init(&context_) != 0) {
      context_ = nullptr;
      return false;
    }
    if (!libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG)) return false;
    return libusb_hotplug_register_callback(context_, LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED, LIBUSB_HOTPLUG_NO_FLAGS,
                                            LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY,
                                            &LibusbHotplug::arrived, this, &handle_) == LIBUSB_SUCCESS;
  }

  bool waitForArrival(std::chrono::milliseconds timeout, const std::atomic<bool>& stop) override {
    arrived_ = false;
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!arrived_ && !stop && std::chrono::steady_clock::now() < end) {
      timeval slice{0, 100'000};  // 100 ms slices keep stop() prompt
      libusb_handle_events_timeout_completed(context_, &slice, nullptr);
    }
    return arrived_;
  }

 private:
  static int LIBUSB_CALL arrived(libusb_context*, libusb_device*, libusb_hotplug_event, void* self) {
    static_cast<LibusbHotplug*>(self)->arrived_ = true;
    return 0;  // stay registered
  }

  libusb_context* context_ = nullptr;
  libusb_hotplug_callback_handle handle_ = 0;
  bool arrived_ = false;
};

}  // namespace

std::unique_ptr<UsbHotplug> UsbHotplug::tryCreate() {
  auto hotplug = std::make_unique<LibusbHotplug>();
  if (!hotplug->start()) return nullptr;
  return hotplug;
}

}  // namespace sosvr::hmd
