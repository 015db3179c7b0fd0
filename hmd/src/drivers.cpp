#include <array>
#include <optional>
#include <type_traits>

#include "sosvr/hmd/device_clock.hpp"
#include "sosvr/hmd/driver.hpp"
#include "sosvr/hmd/rift_packet.hpp"
#include "sosvr/hmd/tracker_packet.hpp"
#include "sosvr/hmd/vive_packet.hpp"
#include "sosvr/hmd/vive_scales.hpp"

namespace sosvr::hmd {

namespace {

// The report if it is this driver's kind and parses; otherwise counted as another kind or as malformed.
template <class Parse>
auto decodeOwnReport(std::span<const uint8_t> report, uint8_t id, Parse parse, DriverStats& stats)
    -> std::optional<std::decay_t<decltype(parse(report).value())>> {
  if (report.empty() || report[0] != id) {
    ++stats.other_reports;
    return std::nullopt;
  }
  const auto parsed = parse(report);
  if (!parsed) {
    ++stats.malformed;
    stats.last_error = parsed.error();
    return std::nullopt;
  }
  ++stats.reports;
  return parsed.value();
}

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
      sink.onImuSample({deviceNs[k] + offset, viveAccelToHead(s.accel_raw, scales_.ranges, scales_.calibration),
                        viveGyroToHead(s.gyro_raw, scales_.ranges, scales_.calibration)});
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

constexpr KnownDevice kKnownDevices[] = {
    {0x2833, 0x0021, "Oculus Rift DK2", "rift"},
    {0x2833, 0x0031, "Oculus Rift CV1", "rift"},
    {0x28de, 0x2000, "HTC Vive headset IMU", "vive"},
    {0x1209, 0x0001, "generic sosvr 6-DoF tracker (pid.codes test id)", "tracker"},
};

}  // namespace

std::unique_ptr<Driver> makeDriver(std::string_view name) {
  if (name == "rift") return std::make_unique<RiftDriver>();
  if (name == "vive") return std::make_unique<ViveDriver>();
  if (name == "tracker") return std::make_unique<TrackerDriver>();
  throw Error("unknown driver '" + std::string(name) + "' (choose rift, vive or tracker)");
}

std::vector<std::string> driverNames() { return {"rift", "vive", "tracker"}; }

bool driverAcceptsReport(std::string_view driver, std::span<const uint8_t> report) {
  if (driver == "rift") return static_cast<bool>(parseRiftSensorReport(report));
  if (driver == "vive") return static_cast<bool>(parseViveImuReport(report));
  if (driver == "tracker") return static_cast<bool>(parseTrackerReport(report));
  throw Error("unknown driver '" + std::string(driver) + "' (choose rift, vive or tracker)");
}

std::span<const KnownDevice> knownDevices() { return kKnownDevices; }

const KnownDevice* findKnownDevice(uint16_t vendorId, uint16_t productId) {
  for (const KnownDevice& d : kKnownDevices)
    if (d.vendor_id == vendorId && d.product_id == productId) return &d;
  return nullptr;
}

}  // namespace sosvr::hmd
