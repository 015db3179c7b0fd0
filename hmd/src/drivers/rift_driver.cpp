// The Oculus Rift DK2/CV1 driver: report 0x0B with two samples each, and the keep-alive that keeps the sensor
// streaming.
#include "sosvr/hmd/drivers/device_clock.hpp"
#include "sosvr/hmd/drivers/rift_packet.hpp"

#include "drivers/own_report.hpp"

namespace sosvr::hmd {

namespace {

constexpr int64_t kRiftKeepAlivePeriodNs = 3'000'000'000;  // well inside the 10 s watchdog, survives a lost report

class RiftDriver : public Driver {
 public:
  std::string_view name() const override { return "rift"; }

  void onOpen(HidDevice& device, int64_t hostNs) override {
    clock_ = TickUnwrapper(32, 1000.0);
    mapper_.reset();
    haveCount_ = false;
    sendKeepAlive(device, hostNs);
  }

  void onTick(HidDevice& device, int64_t hostNs) override {
    if (hostNs - lastKeepAliveNs_ >= kRiftKeepAlivePeriodNs) sendKeepAlive(device, hostNs);
  }

  void onReport(std::span<const uint8_t> report, int64_t receivedNs, SampleSink& sink) override {
    const auto parsed = decodeOwnReport(report, kRiftSensorReportId, parseRiftSensorReport, stats_);
    if (!parsed) return;
    const RiftSensorReport& r = *parsed;
    if (haveCount_) {
      const auto advanced = static_cast<uint16_t>(r.total_sample_count - lastCount_);
      if (advanced > r.sample_count) stats_.dropped_samples += advanced - static_cast<uint64_t>(r.sample_count);
    }
    haveCount_ = true;
    lastCount_ = r.total_sample_count;
    const int64_t firstNs = clock_.unwrapNs(r.timestamp_us);
    const int64_t lastNs = firstNs + (r.sample_count - 1) * kRiftSamplePeriodNs;
    const int64_t offset = mapper_.toHostNs(lastNs, receivedNs) - lastNs;
    for (int i = 0; i < r.sample_count; ++i) {
      sink.onImuSample({firstNs + i * kRiftSamplePeriodNs + offset, r.samples[i].accel_m_s2, r.samples[i].gyro_rad_s});
      ++stats_.samples;
    }
  }

 private:
  void sendKeepAlive(HidDevice& device, int64_t hostNs) {
    const auto report = encodeRiftKeepAlive(0);
    device.sendFeatureReport(report);
    lastKeepAliveNs_ = hostNs;
  }

  TickUnwrapper clock_{32, 1000.0};
  DeviceClockMapper mapper_;
  bool haveCount_ = false;
  uint16_t lastCount_ = 0;
  int64_t lastKeepAliveNs_ = 0;
};

}  // namespace

std::unique_ptr<Driver> makeRiftDriver() { return std::make_unique<RiftDriver>(); }

}  // namespace sosvr::hmd
