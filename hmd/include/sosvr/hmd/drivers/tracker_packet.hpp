#pragma once
// The generic 6-DoF HID tracker report designed for sosvr (docs/generic-tracker.md), so that a DIY tracker
// (a microcontroller with its own pose estimate) can plug in. 44 bytes, little-endian:
//   0 id 0x54 ('T') | 1 u8 version 1 | 2 u8 flags (bit 0 position valid, bit 1 orientation valid) | 3 u8 0 |
//   4 u16 sequence (wraps) | 6 u16 0 | 8 u64 timestamp (µs, device clock) | 16 f32[3] position (m) |
//   28 f32[4] orientation quaternion x, y, z, w — the pose T_world_tracker in DESIGN.md's world frame.
#include <array>
#include <cstdint>
#include <span>

#include "sosvr/core/geometry/pose.hpp"
#include "sosvr/hmd/drivers/parse_result.hpp"

namespace sosvr::hmd {

inline constexpr uint8_t kTrackerReportId = 0x54;
inline constexpr uint8_t kTrackerReportVersion = 1;
inline constexpr size_t kTrackerReportSize = 44;
inline constexpr uint8_t kTrackerPositionValid = 0x01;
inline constexpr uint8_t kTrackerOrientationValid = 0x02;

/// One decoded tracker report. An invalid part holds the identity (origin, no rotation).
struct TrackerReport {
  uint8_t flags = 0;
  uint16_t sequence = 0;
  uint64_t timestamp_us = 0;
  Pose pose;
};

/// Rejects a wrong id, size or version, unknown flag bits, non-zero reserved bytes, non-finite values, a position
/// farther than 1 km, and a quaternion whose norm is off 1 by more than 1e-2 (a nearly unit one is normalized).
ParseResult<TrackerReport> parseTrackerReport(std::span<const uint8_t> report);

/// Builds a report (tests, fake devices, the reference for firmware authors).
std::array<uint8_t, kTrackerReportSize> encodeTrackerReport(const TrackerReport& report);

}  // namespace sosvr::hmd
