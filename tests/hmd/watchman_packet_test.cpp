// The watchman packet parser on packets built from libsurvive's documented layout: each event kind, both protocol
// versions, a report of two packets, malformed reports refused in one line; and the driver across the 32-bit clock's
// wrap (the real controller's capture, 6.4 s long, never reaches one).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "hmd/hmd_test_util.hpp"
#include "sosvr/hmd/drivers/driver.hpp"
#include "sosvr/hmd/drivers/watchman_packet.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"

namespace sosvr::hmd {
namespace {

// A 0x23 report of one packet: time (MSB, LSB) and its payload, the rest of its 29 bytes padding.
std::vector<uint8_t> watchmanReport(uint16_t time, const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> r(1 + kWatchmanPacketBytes, 0x5a);
  r[0] = kWatchmanReportId, r[1] = static_cast<uint8_t>(time >> 8), r[2] = static_cast<uint8_t>(payload.size() + 1);
  r[3] = static_cast<uint8_t>(time & 0xff);
  std::copy(payload.begin(), payload.end(), r.begin() + 4);
  return r;
}

// An IMU sample's 13 bytes: its time byte, accel (1000, -2000, 4096) and gyro (-1, 2, 300).
std::vector<uint8_t> imuBytes(uint8_t timeByte) {
  return {timeByte, 0xe8, 0x03, 0x30, 0xf8, 0x00, 0x10, 0xff, 0xff, 0x02, 0x00, 0x2c, 0x01};
}

std::vector<uint8_t> concat(std::vector<uint8_t> a, const std::vector<uint8_t>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(WatchmanPacket, EachV1EventKindIsReadToTheImuSampleAfterIt) {
  const auto imuOnly = parseWatchmanReport(watchmanReport(0x9a56, concat({0xe8}, imuBytes(0xb8))), WatchmanProtocol::V1);
  ASSERT_TRUE(imuOnly) << imuOnly.error();
  ASSERT_EQ(imuOnly->packets.size(), 1u);
  const WatchmanPacket& p = imuOnly->packets[0];
  ASSERT_TRUE(p.imu.has_value());
  EXPECT_EQ(p.imu->time_ticks, 0x9a56b800u);
  EXPECT_EQ(p.imu->accel_raw, (std::array<int16_t, 3>{1000, -2000, 4096}));
  EXPECT_EQ(p.imu->gyro_raw, (std::array<int16_t, 3>{-1, 2, 300}));
  EXPECT_FALSE(p.light);
  // Input with a button, trigger and touchpad (1 + 1 + 4 bytes), then the sample and lighthouse data.
  const auto input =
      parseWatchmanReport(watchmanReport(1, concat(concat({0xff, 0x01, 0x80, 1, 2, 3, 4}, imuBytes(7)), {0x40, 0x41})), WatchmanProtocol::V1);
  ASSERT_TRUE(input) << input.error();
  EXPECT_TRUE(input->packets[0].input);
  ASSERT_TRUE(input->packets[0].imu.has_value());
  EXPECT_EQ(input->packets[0].imu->accel_raw[2], 4096);
  EXPECT_TRUE(input->packets[0].light);
  // A battery byte, then another event that carries the sample.
  const auto battery = parseWatchmanReport(watchmanReport(2, concat({0xe1, 0x85, 0xe8}, imuBytes(9))), WatchmanProtocol::V1);
  ASSERT_TRUE(battery) << battery.error();
  EXPECT_EQ(battery->packets[0].battery, 0x85);
  EXPECT_TRUE(battery->packets[0].imu.has_value());
  // Lighthouse data alone, a heartbeat, and a status event of unknown length: no sample, nothing refused.
  for (const std::vector<uint8_t>& payload : {std::vector<uint8_t>{0x40, 0x12, 0x34}, std::vector<uint8_t>{0xe2, 0xe8}, std::vector<uint8_t>{0xe6, 0xe8}}) {
    const auto r = parseWatchmanReport(watchmanReport(3, payload), WatchmanProtocol::V1);
    ASSERT_TRUE(r) << r.error();
    EXPECT_FALSE(r->packets[0].imu.has_value());
  }
  EXPECT_TRUE(parseWatchmanReport(watchmanReport(3, {0xe6}), WatchmanProtocol::V1)->packets[0].undecoded);
}

TEST(WatchmanPacket, V2CarriesTheImuSampleFirstAndADoubleReportTwoPackets) {
  const auto v2 = parseWatchmanReport(watchmanReport(0x1234, concat({0xd0}, imuBytes(0x56))), WatchmanProtocol::V2);
  ASSERT_TRUE(v2) << v2.error();
  ASSERT_TRUE(v2->packets[0].imu.has_value());
  EXPECT_EQ(v2->packets[0].imu->time_ticks, 0x12345600u);
  EXPECT_TRUE(v2->packets[0].light);
  EXPECT_FALSE(parseWatchmanReport(watchmanReport(1, {0x50, 0x80, 0x20}), WatchmanProtocol::V2)->packets[0].imu.has_value());
  std::vector<uint8_t> twice = watchmanReport(0x0a0b, concat({0xe8}, imuBytes(1)));
  const std::vector<uint8_t> second = watchmanReport(0x0a0c, concat({0xe8}, imuBytes(2)));
  twice[0] = kWatchmanDoubleReportId;
  twice.insert(twice.end(), second.begin() + 1, second.end());
  const auto both = parseWatchmanReport(twice, WatchmanProtocol::V1);
  ASSERT_TRUE(both) << both.error();
  ASSERT_EQ(both->packets.size(), 2u);
  EXPECT_EQ(both->packets[1].imu->time_ticks, 0x0a0c0200u);
}

TEST(WatchmanPacket, MalformedReportsAreRefusedInOneLine) {
  EXPECT_EQ(parseWatchmanReport(std::vector<uint8_t>{0x20, 0}, WatchmanProtocol::V1).error(), "report id 32 is not a watchman report (35 or 36)");
  EXPECT_EQ(parseWatchmanReport(std::vector<uint8_t>(20, 0x23), WatchmanProtocol::V1).error(), "watchman report 35 is 20 bytes, expected 30");
  std::vector<uint8_t> double24 = watchmanReport(1, {0xe8});
  double24[0] = kWatchmanDoubleReportId;
  EXPECT_EQ(parseWatchmanReport(double24, WatchmanProtocol::V1).error(), "watchman report 36 is 30 bytes, expected 59");
  std::vector<uint8_t> oversize = watchmanReport(1, {0xe8});
  oversize[2] = 28;
  EXPECT_EQ(parseWatchmanReport(oversize, WatchmanProtocol::V1).error(), "watchman packet 1 of 27 bytes (at most 26)");
  EXPECT_EQ(parseWatchmanReport(watchmanReport(1, {0xe8, 1, 2, 3}), WatchmanProtocol::V1).error(),
            "watchman packet 1: an IMU sample cut short by the packet's end");
  EXPECT_EQ(parseWatchmanReport(watchmanReport(1, {0xf2, 1, 2}), WatchmanProtocol::V1).error(),
            "watchman packet 1: an input event cut short by the packet's end");
  EXPECT_EQ(parseWatchmanReport(watchmanReport(1, {0x80, 1}), WatchmanProtocol::V2).error(),
            "watchman packet 1: an IMU sample cut short by the packet's end");
}

TEST(WatchmanDriver, KeepsItsTimeAcrossTheClocksWrapAndSkipsARepeatedSample) {
  auto driver = makeDriver("watchman");
  Capture silent;  // a dongle that answers no feature request: the default ranges, uncalibrated
  silent.device.path = "/dev/hidraw9";
  ReplayTransport transport(silent);
  const auto device = transport.open(silent.device.path);
  driver->onOpen(*device, 0);
  test::CollectingSink sink;
  // Four samples 4 ms apart across 2^32 ticks, the second sent twice, then one 8 ms later (one lost).
  const uint32_t start = 0xffffffffu - 2 * 192000 + 1;
  for (const uint32_t k : {0u, 1u, 1u, 2u, 3u, 5u}) {
    const uint32_t ticks = start + k * 192000;
    driver->onReport(watchmanReport(static_cast<uint16_t>(ticks >> 16), concat({0xe8}, imuBytes(static_cast<uint8_t>(ticks >> 8)))),
                     1'000'000'000 + static_cast<int64_t>(k) * 4'000'000, sink);
  }
  ASSERT_EQ(sink.samples.size(), 5u);
  for (size_t i = 1; i < sink.samples.size(); ++i) EXPECT_GT(sink.samples[i].timestamp_ns, sink.samples[i - 1].timestamp_ns);
  EXPECT_NEAR((sink.samples[3].timestamp_ns - sink.samples[2].timestamp_ns) * 1e-6, 4.0, 0.01) << "across the wrap";
  EXPECT_EQ(driver->stats().dropped_samples, 1u);
  EXPECT_NE(driver->stats().calibration.find("ranges ±2000 °/s, ±8 g (feature report 1 not answered: the default, 4096 counts per g"),
            std::string::npos)
      << driver->stats().calibration;
  // Default ranges: 4096 counts per g.
  EXPECT_NEAR(glm::length(sink.samples[0].accel_m_s2), 9.80665 * std::sqrt(1000.0 * 1000 + 2000 * 2000 + 4096 * 4096) / 4096, 1e-9);
}

}  // namespace
}  // namespace sosvr::hmd
