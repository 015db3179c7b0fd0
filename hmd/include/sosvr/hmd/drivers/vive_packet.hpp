#pragma once
// HTC Vive headset IMU report 0x20 (52 bytes) and its range-modes feature report 0x01, as documented by OpenHMD and
// ouvrt: three samples of 17 bytes (i16 accel[3], i16 gyro[3], u32 time in 48 MHz ticks, u8 sequence), updated
// round-robin, so a report repeats up to two samples already seen. Full-scale ranges come from feature report 0x01:
// gyro ±250·2^g °/s and accel ±2·2^a g (MPU-6500 settings, g and a in 0 … 4).
#include <array>
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "sosvr/hmd/drivers/parse_result.hpp"

namespace sosvr::hmd {

inline constexpr uint8_t kViveImuReportId = 0x20;
inline constexpr size_t kViveImuReportSize = 52;
inline constexpr uint8_t kViveRangeModesReportId = 0x01;
inline constexpr size_t kViveRangeModesReportSize = 64;
inline constexpr double kViveTickHz = 48e6;

/// One decoded 0x20 report in wire order.
struct ViveImuReport {
  struct Sample {
    std::array<int16_t, 3> accel_raw{};
    std::array<int16_t, 3> gyro_raw{};
    uint32_t time_ticks = 0;
    uint8_t sequence = 0;
  };
  std::array<Sample, 3> samples{};
};

/// Full-scale ranges from feature report 0x01.
struct ViveImuRanges {
  double gyro_rad_s = 0.0;   ///< ± full scale
  double accel_m_s2 = 0.0;   ///< ± full scale
};

/// The ranges a Vive headset runs at when it does not answer feature report 0x01: modes 1 and 1, ±500 °/s and ±4 g.
/// Evidence: a real headset at rest reads 8161 counts (median; 8132–8191) of accelerometer, i.e. 8192 per g
/// (docs/hmd.md); with its own calibration that is 9.8105 m/s². Monado's default is the same.
ViveImuRanges viveDefaultRanges();

/// The device's own calibration from its configuration (vive_config.hpp), in the IMU's axes, applied as Monado's
/// driver does: value = full_scale / 32768 · scale · raw − bias (bias in m/s² and rad/s).
struct ViveImuCalibration {
  glm::dvec3 accel_scale{1.0}, accel_bias{0.0};
  glm::dvec3 gyro_scale{1.0}, gyro_bias{0.0};
};

ParseResult<ViveImuReport> parseViveImuReport(std::span<const uint8_t> report);
/// Feature report 0x01 as returned by hid_get_feature_report (id first; 64 bytes, or more with padding).
ParseResult<ViveImuRanges> parseViveRangeModes(std::span<const uint8_t> report);

/// A raw sample in SI units, calibrated, with the IMU's axes turned into the head frame (x right, y up, z back): the
/// MPU's (x, y, z) read as (−x, −z, −y), as ouvrt does.
glm::dvec3 viveAccelToHead(const std::array<int16_t, 3>& raw, const ViveImuRanges& ranges, const ViveImuCalibration& calibration = {});
glm::dvec3 viveGyroToHead(const std::array<int16_t, 3>& raw, const ViveImuRanges& ranges, const ViveImuCalibration& calibration = {});

/// The indices of the samples newer than `lastSequence`, oldest first (all three when `haveLast` is false).
/// Sequence numbers are consecutive modulo 256.
int viveNewSamples(const ViveImuReport& report, bool haveLast, uint8_t lastSequence, std::array<int, 3>& order);

}  // namespace sosvr::hmd
