// HID capture files: parsed strictly and with salvage, then replayed through the Rift and Vive drivers in a device
// session.
#include "fuzz_target.hpp"
#include "sosvr/hmd/transport/capture_file.hpp"
#include "sosvr/hmd/transport/device_session.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sosvr::hmd;
  const std::span<const uint8_t> input(data, size);
  sosvr::fuzz::expectOnlyErrors([&] { parseCapture(input, "fuzz", CaptureTail::Strict); });
  // The Rift's keep-alives, and the Vive's ranges and configuration read from whatever feature answers the capture
  // holds (chunks of a zlib stream of JSON).
  for (const char* driver : {"rift", "vive"})
    sosvr::fuzz::expectOnlyErrors([&] {
      Capture capture = parseCapture(input, "fuzz", CaptureTail::Salvage);
      const HidDeviceInfo device = capture.device;
      ReplayTransport replay(std::move(capture));
      SampleSink sink;
      DeviceSession session(replay, {device.path}, makeDriver(driver), sink);
      // stepReplay ends by itself: at the capture's end or when the device does not come back.
      while (stepReplay(session)) {
      }
    });
  return 0;
}
