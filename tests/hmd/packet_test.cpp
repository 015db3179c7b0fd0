// The pure report parsers: bit packing, sign extension, endianness, and every kind of malformed report.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hmd/hmd_test_util.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/hmd/drivers/report_json.hpp"
#include "sosvr/hmd/drivers/tracker_packet.hpp"
#include "sosvr/hmd/drivers/vive_packet.hpp"

namespace sosvr::hmd {
namespace {

TEST(RiftPacket, Unpacks21BitBigEndianValues) {
  // x = 0x0ABCDE, y = 0x012345, z = 0x1FFFFF (−1): bits laid out from the top of the 8 bytes.
  const std::array<uint8_t, 8> bytes = packRift21({0x0ABCDE, 0x012345, -1});
  const uint64_t expected = ((uint64_t{0x0ABCDE} << 42) | (uint64_t{0x012345} << 21) | uint64_t{0x1FFFFF}) << 1;
  for (int i = 0; i < 8; ++i) EXPECT_EQ(bytes[i], static_cast<uint8_t>(expected >> (56 - 8 * i))) << i;
  const auto values = unpackRift21(std::span<const uint8_t, 8>(bytes));
  EXPECT_EQ(values[0], 0x0ABCDE);
  EXPECT_EQ(values[1], 0x012345);
  EXPECT_EQ(values[2], -1);
}

TEST(RiftPacket, SignExtendsAtThe21BitLimits) {
  for (int32_t v : {0, 1, -1, (1 << 20) - 1, -(1 << 20), -(1 << 20) + 1, 12345, -54321}) {
    const auto bytes = packRift21({v, -v - 1, v / 2});
    const auto back = unpackRift21(std::span<const uint8_t, 8>(bytes));
    EXPECT_EQ(back[0], v);
    EXPECT_EQ(back[1], -v - 1);
    EXPECT_EQ(back[2], v / 2);
  }
  // The top bit set in the first byte is a negative x.
  const std::array<uint8_t, 8> negative{0x80, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(unpackRift21(std::span<const uint8_t, 8>(negative))[0], -(1 << 20));
}

TEST(RiftPacket, DecodesFieldsAndSiUnits) {
  const auto report = test::riftReport(0xBEEF, 0x89ABCDEF, {{{0.5, 9.81, -2.25}, {0.1, -0.2, 3.0}}, {{-1.0, 0.0, 1.0}, {0.0, 0.0, -0.0001}}});
  const auto r = parseRiftSensorReport(report);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->total_sample_count, 0xBEEF);
  EXPECT_EQ(r->timestamp_us, 0x89ABCDEFu);
  EXPECT_NEAR(r->temperature_c, 23.40, 1e-12);
  EXPECT_EQ(r->sample_count, 2);
  EXPECT_NEAR(r->samples[0].accel_m_s2.y, 9.81, 1e-12);
  EXPECT_NEAR(r->samples[0].accel_m_s2.z, -2.25, 1e-12);
  EXPECT_NEAR(r->samples[0].gyro_rad_s.z, 3.0, 1e-12);
  EXPECT_EQ(r->samples[1].gyro_raw[2], -1);
  EXPECT_NEAR(r->samples[1].accel_m_s2.x, -1.0, 1e-12);
}

TEST(RiftPacket, MoreSamplesThanFitKeepsTwo) {
  const auto r = parseRiftSensorReport(test::riftReport(10, 0, {{}, {}}, 5));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->samples_since_last, 5);
  EXPECT_EQ(r->sample_count, 2);
}

TEST(RiftPacket, RejectsMalformedReports) {
  auto good = test::riftReport(1, 1, {{}});
  EXPECT_FALSE(parseRiftSensorReport({}));
  EXPECT_EQ(parseRiftSensorReport({}).error(), "empty report");
  auto wrongId = good;
  wrongId[0] = 0x0C;
  EXPECT_NE(parseRiftSensorReport(wrongId).error().find("report id 12"), std::string::npos);
  for (size_t size : {1u, 2u, 12u, 44u, 62u, 63u, 65u, 128u}) {
    std::vector<uint8_t> resized(good);
    resized.resize(size);
    const auto r = parseRiftSensorReport(resized);
    EXPECT_FALSE(r) << size;
    EXPECT_NE(r.error().find("expected 64"), std::string::npos) << r.error();
  }
}

TEST(RiftPacket, KeepAliveLayout) {
  const auto k = encodeRiftKeepAlive(0x1234, 10000);
  const std::array<uint8_t, 6> expected{0x11, 0x34, 0x12, 0x0B, 0x10, 0x27};
  EXPECT_EQ(k, expected);
}

std::vector<uint8_t> viveReport(const std::array<uint8_t, 3>& sequences, const std::array<uint32_t, 3>& ticks) {
  std::vector<uint8_t> r(52, 0);
  r[0] = kViveImuReportId;
  for (size_t i = 0; i < 3; ++i) {
    const size_t at = 1 + 17 * i;
    const int16_t values[6] = {-16384, 1000, 32767, -32768, 2, -3};  // acc 0..2, gyro 0..2
    for (size_t k = 0; k < 6; ++k) {
      r[at + 2 * k] = static_cast<uint8_t>(values[k]);
      r[at + 2 * k + 1] = static_cast<uint8_t>(static_cast<uint16_t>(values[k]) >> 8);
    }
    for (size_t k = 0; k < 4; ++k) r[at + 12 + k] = static_cast<uint8_t>(ticks[i] >> (8 * k));
    r[at + 16] = sequences[i];
  }
  return r;
}

TEST(VivePacket, DecodesLittleEndianSamplesAndAxes) {
  const auto r = parseViveImuReport(viveReport({7, 8, 9}, {0x01020304, 48000, 96000}));
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->samples[0].accel_raw[0], -16384);
  EXPECT_EQ(r->samples[0].accel_raw[2], 32767);
  EXPECT_EQ(r->samples[0].gyro_raw[0], -32768);
  EXPECT_EQ(r->samples[0].time_ticks, 0x01020304u);
  EXPECT_EQ(r->samples[2].sequence, 9);
  const ViveImuRanges ranges = parseViveRangeModes(std::vector<uint8_t>{1, 0, 1}).value();  // ±250 °/s, ±4 g
  EXPECT_NEAR(ranges.gyro_rad_s, 250.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(ranges.accel_m_s2, 4 * 9.80665, 1e-12);
  const glm::dvec3 a = viveAccelToHead(r->samples[0].accel_raw, ranges);
  // x = −raw0, y = −raw2, z = −raw1; −16384 counts are half of full scale.
  EXPECT_NEAR(a.x, 2 * 9.80665, 1e-9);
  EXPECT_NEAR(a.y, -32767.0 / 32768 * 4 * 9.80665, 1e-9);
  EXPECT_NEAR(a.z, -1000.0 / 32768 * 4 * 9.80665, 1e-9);
}

TEST(VivePacket, RangeModesAreChecked) {
  EXPECT_FALSE(parseViveRangeModes(std::vector<uint8_t>{1, 5, 0}));
  EXPECT_FALSE(parseViveRangeModes(std::vector<uint8_t>{2, 0, 0}));
  EXPECT_FALSE(parseViveRangeModes(std::vector<uint8_t>{1, 0}));
  const auto full = parseViveRangeModes(std::vector<uint8_t>{1, 4, 4});
  ASSERT_TRUE(full);
  EXPECT_NEAR(full->gyro_rad_s, 4000.0 * M_PI / 180.0, 1e-12);
}

TEST(VivePacket, NewSamplesAreOrderedAcrossTheRoundRobinAndTheSequenceWrap) {
  std::array<int, 3> order{};
  // Samples stored round-robin: slot 1 holds the oldest (254), then 255, then 0 in slot 0.
  const auto r = parseViveImuReport(viveReport({0, 254, 255}, {3, 1, 2})).value();
  ASSERT_EQ(viveNewSamples(r, false, 0, order), 3);
  EXPECT_EQ(order[0], 1);
  EXPECT_EQ(order[1], 2);
  EXPECT_EQ(order[2], 0);
  ASSERT_EQ(viveNewSamples(r, true, 254, order), 2);  // 254 already seen
  EXPECT_EQ(order[0], 2);
  EXPECT_EQ(viveNewSamples(r, true, 0, order), 0);     // all seen
}

TEST(VivePacket, RejectsMalformedReports) {
  auto good = viveReport({1, 2, 3}, {1, 2, 3});
  for (size_t size : {0u, 1u, 18u, 51u, 53u, 64u}) {
    auto resized = good;
    resized.resize(size);
    EXPECT_FALSE(parseViveImuReport(resized)) << size;
  }
  good[0] = 0x21;
  EXPECT_FALSE(parseViveImuReport(good));
}

TEST(TrackerPacket, RoundTripsAndValidates) {
  TrackerReport in;
  in.flags = kTrackerPositionValid | kTrackerOrientationValid;
  in.sequence = 65535;
  in.timestamp_us = 0x0123456789ABull;
  in.pose = makePose({0.25, 1.5, -0.75}, glm::normalize(quatFromXyzw(0.1, 0.2, 0.3, 0.9)));
  const auto bytes = encodeTrackerReport(in);
  EXPECT_EQ(bytes[8], 0xAB);  // little-endian timestamp
  const auto out = parseTrackerReport(bytes);
  ASSERT_TRUE(out) << out.error();
  EXPECT_EQ(out->sequence, 65535);
  EXPECT_EQ(out->timestamp_us, in.timestamp_us);
  EXPECT_NEAR(glm::length(out->pose.position - in.pose.position), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(glm::dot(out->pose.orientation, in.pose.orientation)), 1.0, 1e-6);

  auto bad = bytes;
  bad[1] = 2;
  EXPECT_NE(parseTrackerReport(bad).error().find("version 2"), std::string::npos);
  bad = bytes;
  bad[2] = 0x04;
  EXPECT_NE(parseTrackerReport(bad).error().find("unknown bits"), std::string::npos);
  bad = bytes;
  bad[16 + 3] = 0x7F, bad[16 + 2] = 0xC0;  // position x = NaN
  EXPECT_NE(parseTrackerReport(bad).error().find("not finite"), std::string::npos);
  TrackerReport zeroQ = in;
  zeroQ.pose.orientation = glm::dquat(0.0, 0.0, 0.0, 0.0);
  EXPECT_NE(parseTrackerReport(encodeTrackerReport(zeroQ)).error().find("norm"), std::string::npos);
  TrackerReport far = in;
  far.pose.position = {5000.0, 0.0, 0.0};
  EXPECT_FALSE(parseTrackerReport(encodeTrackerReport(far)));
  std::vector<uint8_t> shorter(bytes.begin(), bytes.end() - 1);
  EXPECT_NE(parseTrackerReport(shorter).error().find("expected 44"), std::string::npos);
}

TEST(TrackerPacket, InvalidPartsHoldTheIdentity) {
  TrackerReport in;
  in.flags = kTrackerOrientationValid;
  in.pose = makePose({3.0, 3.0, 3.0}, glm::dquat(1.0, 0.0, 0.0, 0.0));
  const auto out = parseTrackerReport(encodeTrackerReport(in));
  ASSERT_TRUE(out);
  EXPECT_EQ(out->pose.position, glm::dvec3(0.0));
}

TEST(ReportJson, RiftDecodesToSiUnits) {
  const auto report = test::riftReport(3, 1000, {{{0.0, 9.8, 0.0}, {0.0, 1.0, 0.0}}});
  const auto json = nlohmann::json::parse(decodeReportJson("rift", report));
  EXPECT_EQ(json["report_id"], 11);
  EXPECT_EQ(json["timestamp_us"], 1000);
  ASSERT_EQ(json["samples"].size(), 1u);
  EXPECT_NEAR(json["samples"][0]["accel"][1].get<double>(), 9.8, 1e-9);
  EXPECT_NEAR(json["samples"][0]["gyro"][1].get<double>(), 1.0, 1e-9);
  EXPECT_THROW(decodeReportJson("rift", std::vector<uint8_t>{0x0B, 0}), Error);
  EXPECT_THROW(decodeReportJson("psvr", report), Error);
}

TEST(ReportJson, HexParsingAcceptsCommonSpellingsAndNamesBadCharacters) {
  EXPECT_EQ(parseHexBytes("0b 00 ff"), (std::vector<uint8_t>{0x0B, 0x00, 0xFF}));
  EXPECT_EQ(parseHexBytes("0x0B,0x00,0xfF"), (std::vector<uint8_t>{0x0B, 0x00, 0xFF}));
  EXPECT_EQ(parseHexBytes("0b00ff"), (std::vector<uint8_t>{0x0B, 0x00, 0xFF}));
  try {
    parseHexBytes("0b zz");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "hex bytes: 'z' at position 3 is not a hex digit");
  }
  EXPECT_THROW(parseHexBytes("0b0"), Error);
  EXPECT_THROW(parseHexBytes(""), Error);
}

}  // namespace
}  // namespace sosvr::hmd
