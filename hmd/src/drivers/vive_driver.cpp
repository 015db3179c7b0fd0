// The HTC Vive headset IMU driver: report 0x20 with three round-robin samples each, scaled by the device's own
// ranges and calibration.
#include <array>

#include "sosvr/hmd/drivers/device_clock.hpp"
#include "sosvr/hmd/drivers/vive_packet.hpp"
#include "sosvr/hmd/drivers/vive_scales.hpp"

#include "drivers/own_report.hpp"

namespace sosvr::hmd {

namespace {

class ViveDriver : public Driver {
 public:
  std::string_view name() const override { return "vive"; }

  void onOpen(HidDevice& device, int64_t) override {
    scales_ = readViveImuScales(device);
    stats_.calibration = scales_.describe();
    clock_ = TickUnwrapper(32, 1e9 / kViveTickHz);
    mapper_.reset();
    haveSequence_ = false;
  }

  void onReport(std::span<const uint8_t> report, int64_t receivedNs, SampleSink& sink) override {
    const auto parsed = decodeOwnReport(report, kViveImuReportId, parseViveImuReport, stats_);
    if (!parsed) return;
    std::array<int, 3> order{};
    const int fresh = viveNewSamples(*parsed, haveSequence_, lastSequence_, order);
    if (fresh == 0) return;
    std::array<int64_t, 3> deviceNs{};
    for (int k = 0; k < fresh; ++k) {
      const auto& s = parsed->samples[order[k]];
      if (haveSequence_) stats_.dropped_samples += static_cast<uint8_t>(s.sequence - lastSequence_ - 1);
      haveSequence_ = true;
      lastSequence_ = s.sequence;
      deviceNs[k] = clock_.unwrapNs(s.time_ticks);
    }
    // One clock offset per report, from its newest sample (it arrived with the report), so that the samples keep
    // their device spacing: mapping each alone would stamp all of a report's samples with its arrival time.
    const int64_t offset = mapper_.toHostNs(deviceNs[fresh - 1], receivedNs) - deviceNs[fresh - 1];
    for (int k = 0; k < fresh; ++k) {
      const auto& s = parsed->samples[order[k]];
      sink.onImuSample(scales_.sample(deviceNs[k] + offset, s.accel_raw, s.gyro_raw));
      ++stats_.samples;
    }
  }

 private:
  ViveImuScales scales_;
  TickUnwrapper clock_{32, 1e9 / kViveTickHz};
  DeviceClockMapper mapper_;
  bool haveSequence_ = false;
  uint8_t lastSequence_ = 0;
};

}  // namespace

std::unique_ptr<Driver> makeViveDriver() { return std::make_unique<ViveDriver>(); }

}  // namespace sosvr::hmd
