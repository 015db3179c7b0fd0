#include "sosvr/hmd/drivers/vive_packet.hpp"

#include <numbers>
#include <string>

#include "sosvr/hmd/drivers/samples.hpp"

#include "byte_order.hpp"

namespace sosvr::hmd {

ParseResult<ViveImuReport> parseViveImuReport(std::span<const uint8_t> b) {
  using R = ParseResult<ViveImuReport>;
  if (b.empty()) return R::fail("empty report");
  if (b[0] != kViveImuReportId) return R::fail("report id " + std::to_string(b[0]) + " is not the Vive IMU report 32");
  if (b.size() != kViveImuReportSize) return R::fail("Vive IMU report is " + std::to_string(b.size()) + " bytes, expected 52");
  ViveImuReport r;
  for (size_t i = 0; i < 3; ++i) {
    const size_t at = 1 + 17 * i;
    auto& s = r.samples[i];
    for (size_t k = 0; k < 3; ++k) {
      s.accel_raw[k] = bytes::le16s(b, at + 2 * k);
      s.gyro_raw[k] = bytes::le16s(b, at + 6 + 2 * k);
    }
    s.time_ticks = bytes::le32(b, at + 12);
    s.sequence = b[at + 16];
  }
  return R::ok(r);
}

ParseResult<ViveImuRanges> parseViveRangeModes(std::span<const uint8_t> b) {
  using R = ParseResult<ViveImuRanges>;
  if (b.empty()) return R::fail("empty feature report");
  if (b[0] != kViveRangeModesReportId)
    return R::fail("feature report id " + std::to_string(b[0]) + " is not the Vive range modes report 1");
  if (b.size() < 3) return R::fail("Vive range modes report is " + std::to_string(b.size()) + " bytes, expected 64");
  const int gyro = b[1], accel = b[2];
  if (gyro > 4 || accel > 4)
    return R::fail("Vive range modes " + std::to_string(gyro) + "/" + std::to_string(accel) + " are outside 0 ... 4");
  return R::ok({std::numbers::pi / 180.0 * (250 << gyro), kGravity * (2 << accel)});
}

ViveImuRanges viveDefaultRanges() { return parseViveRangeModes(std::array<uint8_t, 3>{kViveRangeModesReportId, 1, 1}).value(); }

namespace {

// Calibrated in the IMU's axes, then turned into the head frame.
glm::dvec3 calibratedToHead(const std::array<int16_t, 3>& raw, double fullScale, const glm::dvec3& scale, const glm::dvec3& bias) {
  const glm::dvec3 imu = fullScale / 32768.0 * scale * glm::dvec3(raw[0], raw[1], raw[2]) - bias;
  return {-imu.x, -imu.z, -imu.y};
}

}  // namespace

glm::dvec3 viveAccelToHead(const std::array<int16_t, 3>& raw, const ViveImuRanges& ranges, const ViveImuCalibration& c) {
  return calibratedToHead(raw, ranges.accel_m_s2, c.accel_scale, c.accel_bias);
}

glm::dvec3 viveGyroToHead(const std::array<int16_t, 3>& raw, const ViveImuRanges& ranges, const ViveImuCalibration& c) {
  return calibratedToHead(raw, ranges.gyro_rad_s, c.gyro_scale, c.gyro_bias);
}

int viveNewSamples(const ViveImuReport& report, bool haveLast, uint8_t lastSequence, std::array<int, 3>& order) {
  const auto& s = report.samples;
  // The oldest of three consecutive sequence numbers is the one the other two follow.
  int oldest = 0;
  if (s[0].sequence == static_cast<uint8_t>(s[1].sequence + 2)) oldest = 1;
  else if (s[1].sequence == static_cast<uint8_t>(s[2].sequence + 2)) oldest = 2;
  int count = 0;
  for (int j = 0; j < 3; ++j) {
    const int i = (oldest + j) % 3;
    const auto ahead = static_cast<uint8_t>(s[i].sequence - lastSequence);
    if (haveLast && (ahead == 0 || ahead > 128)) continue;  // seen already (or older)
    order[count++] = i;
  }
  return count;
}

}  // namespace sosvr::hmd
