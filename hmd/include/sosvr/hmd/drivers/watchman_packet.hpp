#pragma once
// Vive-family "watchman" radio reports (controllers and trackers, through their dongle 28de:2101 or an Index
// controller 28de:2102), as libsurvive documents them: report 0x23 carries one watchman packet of 29 bytes, 0x24
// two (the second at byte 30). A packet is [time MSB, size, time LSB, size − 1 bytes of payload]; the payload
// interleaves input (buttons, trigger, touchpad), status (battery), one IMU sample and lighthouse data:
//   v1 (the Vive wand and tracker under the first base stations): a first byte 111xxxxx is an event: 1111ttmb input
//     (button, trigger, touchpad bytes as its bits say; t m b all 0: a second-generation event, 0xa1 and 8 bytes),
//     1110x001 a battery byte and another event after it, 1110_1___ an IMU sample follows; 0xe2 a heartbeat; any
//     other first byte starts lighthouse data.
//   v2 (the Index controllers): a flags byte IMPL____ (IMU, metadata, input, light), the IMU sample first.
// The IMU sample is 13 bytes: a time byte, then i16 accel[3] and gyro[3] in the IMU's axes; its time in the
// device's 48 MHz ticks is (time MSB, time LSB, that byte, 0): 256-tick resolution, wrapping every 89.5 s.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sosvr/hmd/drivers/parse_result.hpp"

namespace sosvr::hmd {

inline constexpr uint8_t kWatchmanReportId = 0x23;
inline constexpr uint8_t kWatchmanDoubleReportId = 0x24;
inline constexpr size_t kWatchmanPacketBytes = 29;
inline constexpr double kWatchmanTickHz = 48e6;
/// The IMU's sample period: 250 Hz (the real controller's intervals: 1512 of 1555 exactly 4.000 ms, docs/hmd.md).
inline constexpr uint32_t kWatchmanImuPeriodTicks = 192000;

enum class WatchmanProtocol { V1, V2 };

struct WatchmanImuSample {
  uint32_t time_ticks = 0;
  std::array<int16_t, 3> accel_raw{};
  std::array<int16_t, 3> gyro_raw{};
};

/// One packet: what it carried, as far as the protocol says how long each part is.
struct WatchmanPacket {
  std::optional<WatchmanImuSample> imu;
  std::optional<uint8_t> battery;  ///< percent (bit 7: charging)
  bool input = false;              ///< buttons, trigger, touchpad or proximity
  bool light = false;              ///< lighthouse data (not decoded)
  bool undecoded = false;          ///< an event of unknown length: the rest of the packet is unread (no IMU from it)
};

struct WatchmanReport {
  uint8_t report_id = 0;
  std::vector<WatchmanPacket> packets;  ///< one (0x23) or two (0x24)
};

/// Fails on another id, a report shorter than its packets, a packet size past its 29 bytes, or an IMU sample or
/// event cut short by the packet's end.
ParseResult<WatchmanReport> parseWatchmanReport(std::span<const uint8_t> report, WatchmanProtocol protocol);

}  // namespace sosvr::hmd
