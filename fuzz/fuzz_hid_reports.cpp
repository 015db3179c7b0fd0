// The HID report parsers and their drivers: the input is a stream of reports (a length byte, then that many bytes),
// fed to the Rift, Vive, tracker and watchman drivers in turn, as a device thread would. Parsers never throw.
// The first report each driver's parser accepts is also decoded to JSON, and the decoder's rejection (an exception)
// is taken once per input, on the whole input. The decoder only formats what the parser read; decoding every report
// (a few dozen JSON documents per input, allocation-heavy under ASan) took 80% of the target's time, and a throw per
// rejected report (tens of microseconds under ASan: signal stack syscalls) had held it to 300 inputs a second.
#include <array>
#include <string_view>

#include "fuzz_target.hpp"
#include "sosvr/hmd/drivers/driver.hpp"
#include "sosvr/hmd/drivers/report_json.hpp"
#include "sosvr/hmd/drivers/vive_packet.hpp"
#include "sosvr/hmd/drivers/watchman_packet.hpp"

namespace {

using namespace sosvr::hmd;

// A device that answers the Vive's range request, refuses its configuration read (fuzz_usbmon fuzzes that parser)
// and accepts keep-alives; the drivers need one at open.
class NullDevice : public HidDevice {
 public:
  const HidDeviceInfo& info() const override { return info_; }
  ReadResult read(std::span<uint8_t>, int) override { return {}; }
  size_t getFeatureReport(std::span<uint8_t> buffer) override {
    if (buffer[0] != kViveRangeModesReportId) throw HidError(HidError::Kind::Io, "no such feature report");
    const std::array<uint8_t, 3> ranges{kViveRangeModesReportId, 1, 1};
    std::copy(ranges.begin(), ranges.end(), buffer.begin());
    return ranges.size();
  }
  void sendFeatureReport(std::span<const uint8_t>) override {}

 private:
  HidDeviceInfo info_;
};

struct Sink : SampleSink {
  double checksum = 0.0;
  void onImuSample(const ImuSample& s) override { checksum += s.accel_m_s2.x + static_cast<double>(s.timestamp_ns); }
  void onTrackerSample(const TrackerSample& s) override { checksum += s.pose.position.x; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  NullDevice device;
  Sink sink;
  for (const char* name : {"rift", "vive", "tracker", "watchman"}) {
    auto driver = makeDriver(name);
    driver->onOpen(device, 0);
    size_t at = 0;
    int64_t hostNs = 0;
    bool decoded = false;
    while (at < input.size()) {
      const size_t length = std::min<size_t>(input[at], input.size() - at - 1);
      const auto report = input.subspan(at + 1, length);
      hostNs += 1'000'000;
      driver->onReport(report, hostNs, sink);
      driver->onTick(device, hostNs);
      if (!decoded && driverAcceptsReport(name, report)) {
        (void)decodeReportJson(name, report);
        decoded = true;
      }
      at += 1 + length;
    }
    // The whole input as one report: the driver's parser on it, and the decoder's rejection.
    sosvr::fuzz::expectOnlyErrors([&] { decodeReportJson(name, input); });
  }
  (void)parseViveRangeModes(input);  // the driver reads its ranges from the device at open, not from the input
  (void)parseWatchmanReport(input, WatchmanProtocol::V2);  // the drivers ran v1 (no configuration names a model)
  sosvr::fuzz::expectOnlyErrors([&] { parseHexBytes(std::string_view(reinterpret_cast<const char*>(data), size)); });
  return 0;
}
