#pragma once
// A HidTransport decorator that writes everything the devices it opens say and are told into a capture file, so a
// live session can be replayed later. The file is created at the first open (it needs the device's description);
// later opens of the same session (a reconnect) add a Reconnect record. Times are relative to the first open.
#include <memory>
#include <string>

#include "sosvr/hmd/transport/capture_file.hpp"
#include "sosvr/hmd/transport/hid_transport.hpp"

namespace sosvr::hmd {

class RecordingTransport : public HidTransport {
 public:
  RecordingTransport(HidTransport& inner, std::string path);
  ~RecordingTransport() override;

  std::vector<HidDeviceInfo> enumerate(uint16_t vendorId = 0, uint16_t productId = 0) override;
  using HidTransport::open;
  std::unique_ptr<HidDevice> open(const std::string& path) override;

  /// Records written so far (0 before the first open).
  size_t records() const;

  struct Shared;

 private:
  HidTransport& inner_;
  std::shared_ptr<Shared> shared_;
};

}  // namespace sosvr::hmd
