// The generic 6-DoF tracker driver (docs/generic-tracker.md): one pose per report; repeats and late reports are
// dropped.
#include "sosvr/hmd/drivers/device_clock.hpp"
#include "sosvr/hmd/drivers/tracker_packet.hpp"

#include "drivers/own_report.hpp"

namespace sosvr::hmd {

namespace {

class TrackerDriver : public Driver {
 public:
  std::string_view name() const override { return "tracker"; }

  void onOpen(HidDevice&, int64_t) override {
    mapper_.reset();
    haveSequence_ = false;
  }

  void onReport(std::span<const uint8_t> report, int64_t receivedNs, SampleSink& sink) override {
    const auto parsed = decodeOwnReport(report, kTrackerReportId, parseTrackerReport, stats_);
    if (!parsed) return;
    const TrackerReport& r = *parsed;
    if (haveSequence_) {
      const auto advanced = static_cast<uint16_t>(r.sequence - lastSequence_);
      if (advanced == 0 || advanced > 0x8000) return;  // a repeat or a late report: nothing new
      stats_.dropped_samples += advanced - 1u;
    }
    haveSequence_ = true;
    lastSequence_ = r.sequence;
    const auto deviceNs = static_cast<int64_t>(r.timestamp_us * 1000);
    sink.onTrackerSample({mapper_.toHostNs(deviceNs, receivedNs), r.pose, (r.flags & kTrackerPositionValid) != 0,
                          (r.flags & kTrackerOrientationValid) != 0});
    ++stats_.samples;
  }

 private:
  DeviceClockMapper mapper_;
  bool haveSequence_ = false;
  uint16_t lastSequence_ = 0;
};

}  // namespace

std::unique_ptr<Driver> makeTrackerDriver() { return std::make_unique<TrackerDriver>(); }

}  // namespace sosvr::hmd
