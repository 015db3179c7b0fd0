// The Vive-family watchman driver (controllers and trackers over their radio): reports 0x23 and 0x24, one IMU sample
// in a packet at most, scaled by the device's own ranges and calibration (read through the dongle as the headset's
// are), stamped on its 48 MHz clock mapped to the host's. The samples have no sequence number: a sample repeated is
// one whose time does not advance, and samples lost are counted from the gaps in the 250 Hz time base.
#include <array>
#include <cmath>
#include <utility>

#include "sosvr/hmd/drivers/device_clock.hpp"
#include "sosvr/hmd/drivers/vive_scales.hpp"
#include "sosvr/hmd/drivers/watchman_packet.hpp"

#include "drivers/own_report.hpp"

namespace sosvr::hmd {

namespace {

class WatchmanDriver : public Driver {
 public:
  std::string_view name() const override { return "watchman"; }

  void onOpen(HidDevice& device, int64_t) override {
    scales_ = readViveImuScales(device, watchmanDefaultRanges());
    scales_.calibration = watchmanCalibration(scales_.calibration);
    protocol_ = watchmanProtocolFor(scales_.config);
    stats_.calibration = scales_.describe() + (protocol_ == WatchmanProtocol::V2 ? "; watchman protocol v2" : "; watchman protocol v1");
    clock_.reset();
    mapper_.reset();
    haveLast_ = false;
  }

  void onReport(std::span<const uint8_t> report, int64_t receivedNs, SampleSink& sink) override {
    const auto parsed = decodeOwnReport(report, {kWatchmanReportId, kWatchmanDoubleReportId},
                                        [&](std::span<const uint8_t> r) { return parseWatchmanReport(r, protocol_); }, stats_);
    if (!parsed) return;
    // At most one sample a packet, two packets a report.
    std::array<std::pair<int64_t, const WatchmanImuSample*>, 2> fresh{};
    size_t count = 0;
    for (const WatchmanPacket& packet : parsed->packets) {
      if (!packet.imu) continue;
      const uint32_t ticks = packet.imu->time_ticks;
      if (haveLast_) {
        const uint32_t ahead = ticks - lastTicks_;
        if (ahead == 0 || ahead > 0x80000000u) continue;  // seen already (or older)
        const long periods = std::lround(static_cast<double>(ahead) / kWatchmanImuPeriodTicks);
        if (periods > 1) stats_.dropped_samples += static_cast<uint64_t>(periods - 1);
      }
      haveLast_ = true;
      lastTicks_ = ticks;
      fresh[count++] = {clock_.unwrapNs(ticks), &*packet.imu};
    }
    if (count == 0) return;
    // One clock offset per report, from its newest sample, so that a 0x24's two samples keep their device spacing.
    const int64_t newest = fresh[count - 1].first;
    const int64_t offset = mapper_.toHostNs(newest, receivedNs) - newest;
    for (size_t k = 0; k < count; ++k) {
      sink.onImuSample(scales_.sample(fresh[k].first + offset, fresh[k].second->accel_raw, fresh[k].second->gyro_raw));
      ++stats_.samples;
    }
  }

 private:
  ViveImuScales scales_;
  WatchmanProtocol protocol_ = WatchmanProtocol::V1;
  TickUnwrapper clock_{32, 1e9 / kWatchmanTickHz};
  DeviceClockMapper mapper_;
  bool haveLast_ = false;
  uint32_t lastTicks_ = 0;
};

}  // namespace

std::unique_ptr<Driver> makeWatchmanDriver() { return std::make_unique<WatchmanDriver>(); }

}  // namespace sosvr::hmd
