#pragma once
// A HidTransport that plays a capture back: enumeration shows the recorded device (and nothing while it was
// unplugged), reads return the recorded input reports with their recorded host times, feature requests get the
// recorded answers, in their order. The same drivers run on it as on hidapi, which is what makes captures useful for
// tests.
#include <memory>
#include <vector>

#include "sosvr/hmd/transport/capture_file.hpp"
#include "sosvr/hmd/transport/hid_transport.hpp"

namespace sosvr::hmd {

enum class ReplayPacing {
  AsFastAsPossible,  ///< deterministic: reads never wait; a disconnect lasts until the next enumeration
  RealTime,          ///< reports arrive at their recorded times (relative to the first open)
};

class ReplayTransport : public HidTransport {
 public:
  explicit ReplayTransport(Capture capture, ReplayPacing pacing = ReplayPacing::AsFastAsPossible);
  ~ReplayTransport() override;

  std::vector<HidDeviceInfo> enumerate(uint16_t vendorId = 0, uint16_t productId = 0) override;
  using HidTransport::open;
  std::unique_ptr<HidDevice> open(const std::string& path) override;
  int64_t nowNs() const override;

  /// Feature reports the host sent during the replay, with the capture time they were sent at.
  std::vector<CaptureRecord> sentReports() const;
  const HidDeviceInfo& recordedDevice() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace sosvr::hmd
