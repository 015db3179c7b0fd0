#include "sosvr/hmd/drivers/rift_packet.hpp"

#include <cassert>
#include <string>

#include "byte_order.hpp"

namespace sosvr::hmd {

namespace {
int32_t signExtend21(uint32_t v) { return static_cast<int32_t>(v << 11) >> 11; }
}  // namespace

std::array<int32_t, 3> unpackRift21(std::span<const uint8_t, 8> b) {
  const uint32_t x = (uint32_t{b[0]} << 13) | (uint32_t{b[1]} << 5) | (uint32_t{b[2]} >> 3);
  const uint32_t y = ((uint32_t{b[2]} & 0x07u) << 18) | (uint32_t{b[3]} << 10) | (uint32_t{b[4]} << 2) | (uint32_t{b[5]} >> 6);
  const uint32_t z = ((uint32_t{b[5]} & 0x3Fu) << 15) | (uint32_t{b[6]} << 7) | (uint32_t{b[7]} >> 1);
  return {signExtend21(x), signExtend21(y), signExtend21(z)};
}

std::array<uint8_t, 8> packRift21(const std::array<int32_t, 3>& values) {
  uint64_t bits = 0;  // 63 bits used: x, y, z from the top, then one zero bit
  for (int32_t v : values) {
    assert(v >= -(1 << 20) && v < (1 << 20));
    bits = (bits << 21) | (static_cast<uint32_t>(v) & 0x1FFFFFu);
  }
  bits <<= 1;
  std::array<uint8_t, 8> out{};
  for (int i = 0; i < 8; ++i) out[i] = static_cast<uint8_t>(bits >> (56 - 8 * i));
  return out;
}

ParseResult<RiftSensorReport> parseRiftSensorReport(std::span<const uint8_t> b) {
  using R = ParseResult<RiftSensorReport>;
  if (b.empty()) return R::fail("empty report");
  if (b[0] != kRiftSensorReportId) return R::fail("report id " + std::to_string(b[0]) + " is not the Rift sensor report 11");
  if (b.size() != kRiftSensorReportSize)
    return R::fail("Rift sensor report is " + std::to_string(b.size()) + " bytes, expected 64");
  RiftSensorReport r;
  r.last_command_id = bytes::le16(b, 1);
  r.samples_since_last = b[3];
  r.total_sample_count = bytes::le16(b, 4);
  r.temperature_c = bytes::le16s(b, 6) * 0.01;
  r.timestamp_us = bytes::le32(b, 8);
  r.sample_count = r.samples_since_last < 2 ? r.samples_since_last : 2;
  for (int i = 0; i < r.sample_count; ++i) {
    auto& s = r.samples[i];
    const size_t at = 12 + 16 * static_cast<size_t>(i);
    s.accel_raw = unpackRift21(b.subspan(at).first<8>());
    s.gyro_raw = unpackRift21(b.subspan(at + 8).first<8>());
    s.accel_m_s2 = glm::dvec3(s.accel_raw[0], s.accel_raw[1], s.accel_raw[2]) * kRiftAccelUnit;
    s.gyro_rad_s = glm::dvec3(s.gyro_raw[0], s.gyro_raw[1], s.gyro_raw[2]) * kRiftGyroUnit;
  }
  for (int k = 0; k < 3; ++k) r.magnetometer_raw[k] = bytes::le16s(b, 44 + 2 * static_cast<size_t>(k));
  r.frame_count = bytes::le16(b, 50);
  r.frame_timestamp_us = bytes::le32(b, 52);
  return R::ok(r);
}

std::array<uint8_t, 6> encodeRiftKeepAlive(uint16_t commandId, uint16_t intervalMs) {
  std::array<uint8_t, 6> out{kRiftKeepAliveReportId, 0, 0, 0x0B, 0, 0};
  bytes::putLe16(&out[1], commandId);
  bytes::putLe16(&out[4], intervalMs);
  return out;
}

}  // namespace sosvr::hmd
