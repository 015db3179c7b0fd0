#include "sosvr/hmd/drivers/watchman_packet.hpp"

#include <string>

#include "byte_order.hpp"

namespace sosvr::hmd {

namespace {

constexpr size_t kImuBytes = 13;
constexpr uint8_t kHeartbeat = 0xe2;

// The 13-byte IMU sample at `at` of the payload; `time` is the packet's 16-bit time (MSB, LSB).
WatchmanImuSample imuSample(std::span<const uint8_t> payload, size_t at, uint16_t time) {
  WatchmanImuSample s;
  s.time_ticks = static_cast<uint32_t>(time) << 16 | static_cast<uint32_t>(payload[at]) << 8;
  for (size_t k = 0; k < 3; ++k) {
    s.accel_raw[k] = bytes::le16s(payload, at + 1 + 2 * k);
    s.gyro_raw[k] = bytes::le16s(payload, at + 7 + 2 * k);
  }
  return s;
}

// v1: events until lighthouse data or the payload's end (a battery event is followed by another; at most a few).
std::optional<std::string> readV1(std::span<const uint8_t> p, uint16_t time, WatchmanPacket& out) {
  size_t i = 0;
  for (int events = 0; events < 4; ++events) {
    if (i >= p.size()) return std::nullopt;
    const uint8_t flags = p[i];
    if ((flags & 0xe0) != 0xe0) {
      out.light = true;  // the rest is lighthouse data
      return std::nullopt;
    }
    if (flags == kHeartbeat) return std::nullopt;
    ++i;
    if (flags & 0x10) {
      out.input = true;
      if (flags & 0x07) {  // first generation: button, trigger, touchpad, in that order
        i += (flags & 0x01 ? 1 : 0) + (flags & 0x04 ? 1 : 0) + (flags & 0x02 ? 4 : 0);
      } else {  // second generation: a type byte; 0xa1 (grip and proximity) is the one known
        if (i >= p.size()) return "a second-generation input event without its type";
        if (p[i] != 0xa1) {
          out.undecoded = true;
          return std::nullopt;
        }
        i += 8;
      }
      if (i > p.size()) return "an input event cut short by the packet's end";
    } else {
      if (flags & 0x06) {  // a status event of unknown length
        out.undecoded = true;
        return std::nullopt;
      }
      if (flags & 0x01) {
        if (i >= p.size()) return "a battery event without its byte";
        out.battery = p[i++];
        continue;  // another event follows; this one's IMU bit says nothing
      }
    }
    if (flags & 0x08) {
      if (p.size() - i < kImuBytes) return "an IMU sample cut short by the packet's end";
      out.imu = imuSample(p, i, time);
      i += kImuBytes;
    }
    out.light = i < p.size();
    return std::nullopt;
  }
  out.undecoded = true;
  return std::nullopt;
}

// v2: the flags byte, the IMU sample first, then metadata, input and lighthouse data (only the IMU is read).
std::optional<std::string> readV2(std::span<const uint8_t> p, uint16_t time, WatchmanPacket& out) {
  if (p.empty() || p[0] == kHeartbeat) return std::nullopt;
  const uint8_t flags = p[0];
  out.input = (flags & 0x20) != 0;
  out.light = (flags & 0x10) != 0;
  if (!(flags & 0x80)) return std::nullopt;
  if (p.size() - 1 < kImuBytes) return "an IMU sample cut short by the packet's end";
  out.imu = imuSample(p, 1, time);
  return std::nullopt;
}

}  // namespace

ParseResult<WatchmanReport> parseWatchmanReport(std::span<const uint8_t> b, WatchmanProtocol protocol) {
  using R = ParseResult<WatchmanReport>;
  if (b.empty()) return R::fail("empty report");
  if (b[0] != kWatchmanReportId && b[0] != kWatchmanDoubleReportId)
    return R::fail("report id " + std::to_string(b[0]) + " is not a watchman report (35 or 36)");
  const size_t count = b[0] == kWatchmanDoubleReportId ? 2 : 1;
  if (b.size() < 1 + count * kWatchmanPacketBytes)
    return R::fail("watchman report " + std::to_string(b[0]) + " is " + std::to_string(b.size()) + " bytes, expected " +
                   std::to_string(1 + count * kWatchmanPacketBytes));
  WatchmanReport r;
  r.report_id = b[0];
  for (size_t k = 0; k < count; ++k) {
    const std::span<const uint8_t> packet = b.subspan(1 + k * kWatchmanPacketBytes, kWatchmanPacketBytes);
    const size_t payloadBytes = packet[1] == 0 ? 0 : packet[1] - 1u;
    if (3 + payloadBytes > kWatchmanPacketBytes)
      return R::fail("watchman packet " + std::to_string(k + 1) + " of " + std::to_string(payloadBytes) + " bytes (at most 26)");
    const uint16_t time = static_cast<uint16_t>(packet[0] << 8 | packet[2]);
    WatchmanPacket out;
    const std::span<const uint8_t> payload = packet.subspan(3, payloadBytes);
    if (const auto why = protocol == WatchmanProtocol::V1 ? readV1(payload, time, out) : readV2(payload, time, out))
      return R::fail("watchman packet " + std::to_string(k + 1) + ": " + *why);
    r.packets.push_back(out);
  }
  return R::ok(std::move(r));
}

}  // namespace sosvr::hmd
