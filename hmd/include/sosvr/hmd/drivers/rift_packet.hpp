#pragma once
// Oculus Rift DK2 / CV1 tracker sensor report 0x0B (64 bytes, little-endian fields) and the keep-alive feature
// report 0x11. Layout as documented by OpenHMD's rift driver:
//   0 id 0x0B | 1 u16 last command id | 3 u8 samples since the last report | 4 u16 total sample count |
//   6 i16 temperature (0.01 °C) | 8 u32 timestamp (µs, wraps every 71.6 min) | 12 two samples of 16 bytes
//   (accel 8 bytes, gyro 8 bytes: three big-endian signed 21-bit values each, units 1e-4 m/s² and 1e-4 rad/s) |
//   44 i16[3] magnetometer (1e-4 gauss) | 50 u16 frame count | 52 u32 frame timestamp | 56.. camera sync fields.
#include <array>
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "sosvr/hmd/drivers/parse_result.hpp"

namespace sosvr::hmd {

inline constexpr uint8_t kRiftSensorReportId = 0x0B;
inline constexpr size_t kRiftSensorReportSize = 64;
inline constexpr uint8_t kRiftKeepAliveReportId = 0x11;
inline constexpr uint16_t kRiftKeepAliveIntervalMs = 10000;  ///< the sensor stops reporting after this without a keep-alive
inline constexpr int64_t kRiftSamplePeriodNs = 1'000'000;     ///< the IMU samples at 1 kHz
inline constexpr double kRiftAccelUnit = 1e-4;               ///< m/s² per count
inline constexpr double kRiftGyroUnit = 1e-4;                ///< rad/s per count

/// One decoded 0x0B report, raw counts kept next to SI values so that tests can check the bit packing.
struct RiftSensorReport {
  struct Sample {
    std::array<int32_t, 3> accel_raw{};
    std::array<int32_t, 3> gyro_raw{};
    glm::dvec3 accel_m_s2{0.0};
    glm::dvec3 gyro_rad_s{0.0};
  };
  uint16_t last_command_id = 0;
  uint8_t samples_since_last = 0;  ///< may exceed 2: the report then carries only the first two
  uint16_t total_sample_count = 0;
  double temperature_c = 0.0;
  uint32_t timestamp_us = 0;       ///< device clock of the first sample; later samples follow at 1 ms
  std::array<Sample, 2> samples{};
  int sample_count = 0;            ///< samples present in this report: min(samples_since_last, 2)
  std::array<int16_t, 3> magnetometer_raw{};
  uint16_t frame_count = 0;
  uint32_t frame_timestamp_us = 0;
};

/// Parses a 0x0B report (exactly 64 bytes, id first).
ParseResult<RiftSensorReport> parseRiftSensorReport(std::span<const uint8_t> report);

/// Three signed 21-bit values, big-endian, packed into 8 bytes (the last bit unused).
std::array<int32_t, 3> unpackRift21(std::span<const uint8_t, 8> bytes);
/// The inverse, for building test reports and fake devices; values outside ±2^20 are a contract violation.
std::array<uint8_t, 8> packRift21(const std::array<int32_t, 3>& values);

/// The DK2/CV1 keep-alive feature report: id, command id, keep-alive type (0x0B: IMU and IR LEDs), interval in ms.
std::array<uint8_t, 6> encodeRiftKeepAlive(uint16_t commandId, uint16_t intervalMs = kRiftKeepAliveIntervalMs);

}  // namespace sosvr::hmd
