#pragma once
// Builders for HID test data: Rift reports from SI values, captures in memory and on disk; a sink keeping samples.
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "scratch_folder.hpp"
#include "sosvr/hmd/drivers/driver.hpp"
#include "sosvr/hmd/drivers/rift_packet.hpp"
#include "sosvr/hmd/transport/capture_file.hpp"

namespace sosvr::hmd::test {

/// Keeps every IMU sample a driver delivers.
struct CollectingSink : SampleSink {
  std::vector<ImuSample> samples;
  void onImuSample(const ImuSample& s) override { samples.push_back(s); }
};

inline std::array<int32_t, 3> riftCounts(const glm::dvec3& v, double unit) {
  return {static_cast<int32_t>(std::lround(v.x / unit)), static_cast<int32_t>(std::lround(v.y / unit)),
          static_cast<int32_t>(std::lround(v.z / unit))};
}

struct RiftSampleValues {
  glm::dvec3 accel_m_s2{0.0, 9.80665, 0.0};
  glm::dvec3 gyro_rad_s{0.0};
};

/// A 64-byte 0x0B report carrying `samples` (at most 2 are stored; `since` is the samples-since-last field).
inline std::vector<uint8_t> riftReport(uint16_t totalCount, uint32_t timestampUs, const std::vector<RiftSampleValues>& samples,
                                       int since = -1) {
  std::vector<uint8_t> r(64, 0);
  r[0] = kRiftSensorReportId;
  r[3] = static_cast<uint8_t>(since < 0 ? samples.size() : static_cast<size_t>(since));
  r[4] = static_cast<uint8_t>(totalCount);
  r[5] = static_cast<uint8_t>(totalCount >> 8);
  r[6] = 0x24;
  r[7] = 0x09;
  for (int k = 0; k < 4; ++k) r[8 + k] = static_cast<uint8_t>(timestampUs >> (8 * k));
  for (size_t i = 0; i < samples.size() && i < 2; ++i) {
    const auto accel = packRift21(riftCounts(samples[i].accel_m_s2, kRiftAccelUnit));
    const auto gyro = packRift21(riftCounts(samples[i].gyro_rad_s, kRiftGyroUnit));
    std::copy(accel.begin(), accel.end(), r.begin() + 12 + 16 * static_cast<long>(i));
    std::copy(gyro.begin(), gyro.end(), r.begin() + 20 + 16 * static_cast<long>(i));
  }
  return r;
}

/// The turning rate of the captures that turn a Rift about the vertical, rad/s.
inline constexpr double kYawRate = 0.5;

/// A pose's heading: the angle of its forward direction (−z) about the vertical, counterclockwise seen from above.
inline double yawOf(const glm::dquat& q) {
  const glm::dvec3 forward = q * glm::dvec3(0.0, 0.0, -1.0);
  return std::atan2(-forward.x, -forward.z);
}

inline HidDeviceInfo riftDevice(const std::string& path = "/dev/hidraw3") {
  HidDeviceInfo d;
  d.path = path;
  d.vendor_id = 0x2833;
  d.product_id = 0x0021;
  d.product = "Rift DK2";
  d.serial = "TEST0001";
  d.interface_number = 0;
  return d;
}

inline void addRecord(Capture& capture, CaptureRecordType type, int64_t timeNs, std::vector<uint8_t> payload = {}) {
  CaptureRecord r;
  r.type = type;
  r.time_ns = timeNs;
  r.payload = std::move(payload);
  capture.records.push_back(std::move(r));
}

/// Writes `capture` through CaptureWriter (the real writer) to `path`.
inline void writeCapture(const Capture& capture, const std::filesystem::path& path) {
  CaptureWriter writer(path.string(), capture.device);
  for (const CaptureRecord& r : capture.records) {
    if (r.type == CaptureRecordType::Reconnect) writer.appendReconnect(r.time_ns, r.device);
    else writer.append(r.type, r.time_ns, r.payload);
  }
}

using sosvr::test::ScratchFolder;

}  // namespace sosvr::hmd::test
