// A Vive-family configuration as devices write it: the flash area holds bytes after the zlib stream's end (real
// Index and Vive headsets: 2 of them), which zlib, and Monado's and ouvrt's drivers with it, never read; truncated
// and corrupt streams are still refused in one line; the first devices' calibration at the top level and the later
// ones' in "imu" are both read.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include "sosvr/hmd/drivers/vive_config.hpp"
#include "sosvr/hmd/drivers/vive_scales.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"

namespace sosvr::hmd {
namespace {

std::vector<uint8_t> zlibCompressed(const std::string& text) {
  uLongf size = compressBound(static_cast<uLong>(text.size()));
  std::vector<uint8_t> out(size);
  EXPECT_EQ(compress2(out.data(), &size, reinterpret_cast<const Bytef*>(text.data()), static_cast<uLong>(text.size()), 9), Z_OK);
  out.resize(size);
  return out;
}

// A headset's, the first Vive's layout: the four calibration vectors at the top level.
const std::string kHeadsetJson = R"({"device_class": "hmd", "model_number": "Utah MP", "device_serial_number": "LHR-0000TEST",
  "acc_bias": [0.12, -0.05, 0.31], "acc_scale": [0.998, 1.002, 0.995], "gyro_bias": [0.004, -0.002, 0.001],
  "gyro_scale": [1.0, 1.0, 1.0], "device_vid": 10462, "device_pid": 8192})";

// An Index controller's: in "imu", with the IMU's pose beside it and no gyro_scale.
const std::string kControllerJson = R"({"device_class": "controller", "model_number": "Knuckles Right",
  "device_serial_number": "LHR-1111TEST", "mb_serial_number": "MB-2", "imu": {"acc_bias": [0.2, 0.1, -0.3],
  "acc_scale": [1.01, 0.99, 1.0], "gyro_bias": [-0.01, 0.02, 0.0], "plus_x": [1, 0, 0], "plus_z": [0, 0, 1],
  "position": [0.0, 0.01, 0.02]}})";

TEST(ViveConfig, BytesAfterTheStreamsEndAreCountedAndNotRead) {
  std::vector<uint8_t> flash = zlibCompressed(kHeadsetJson);
  const size_t streamBytes = flash.size();
  flash.insert(flash.end(), {0x00, 0x00});  // as the real headsets' reads end
  const auto padded = parseViveConfig(flash);
  ASSERT_TRUE(padded) << padded.error();
  EXPECT_EQ(padded->trailing_bytes, 2u);
  ASSERT_TRUE(padded->imu.has_value());
  EXPECT_DOUBLE_EQ(padded->imu->accel_scale.z, 0.995);
  EXPECT_DOUBLE_EQ(padded->imu->gyro_bias.x, 0.004);
  EXPECT_EQ(padded->serial, "LHR-0000TEST");
  EXPECT_EQ(padded->model_number, "Utah MP");
  // Erased flash (0xff) after it reads the same.
  flash.resize(streamBytes);
  flash.insert(flash.end(), 300, 0xff);
  const auto erased = parseViveConfig(flash);
  ASSERT_TRUE(erased) << erased.error();
  EXPECT_EQ(erased->trailing_bytes, 300u);
  EXPECT_EQ(parseViveConfig(zlibCompressed(kHeadsetJson))->trailing_bytes, 0u);
}

TEST(ViveConfig, TruncatedAndCorruptStreamsAreStillRefusedInOneLine) {
  const std::vector<uint8_t> stream = zlibCompressed(kHeadsetJson);
  const auto truncated = parseViveConfig(std::span(stream).first(stream.size() - 6));
  ASSERT_FALSE(truncated);
  EXPECT_EQ(truncated.error().rfind("Vive configuration: compressed data ends early", 0), 0u) << truncated.error();
  std::vector<uint8_t> corrupt = stream;
  for (size_t i = 10; i < 20; ++i) corrupt[i] ^= 0xa5;
  const auto bad = parseViveConfig(corrupt);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().rfind("Vive configuration: corrupt compressed data at byte ", 0), 0u) << bad.error();
  // Padding does not excuse a truncated stream: the end zlib needs never comes.
  std::vector<uint8_t> cutThenPadded(stream.begin(), stream.end() - 6);
  cutThenPadded.insert(cutThenPadded.end(), 6, 0x00);
  EXPECT_FALSE(parseViveConfig(cutThenPadded));
  EXPECT_FALSE(parseViveConfig(std::vector<uint8_t>{}));
  EXPECT_EQ(parseViveConfig(std::vector<uint8_t>{0x1f, 0x8b, 8, 0}).error(),
            "Vive configuration: a gzip stream where a zlib stream was expected");
  for (const std::string& error : {truncated.error(), bad.error()}) EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(ViveConfig, TheLaterDevicesCalibrationIsReadFromItsImuObject) {
  const auto config = parseViveConfigJson(kControllerJson);
  ASSERT_TRUE(config) << config.error();
  ASSERT_TRUE(config->imu.has_value());
  EXPECT_DOUBLE_EQ(config->imu->accel_bias.z, -0.3);
  EXPECT_DOUBLE_EQ(config->imu->accel_scale.x, 1.01);
  EXPECT_DOUBLE_EQ(config->imu->gyro_bias.y, 0.02);
  EXPECT_EQ(config->imu->gyro_scale, glm::dvec3(1.0));  // the Index controllers keep none: unscaled
  EXPECT_EQ(config->device_class, "controller");
  EXPECT_EQ(config->model_number, "Knuckles Right");
  EXPECT_EQ(config->serial, "LHR-1111TEST");
  EXPECT_EQ(config->mainboard_serial, "MB-2");
  EXPECT_EQ(parseViveConfigJson(R"({"imu": {"acc_scale": [3, 1, 1]}})").error(),
            "Vive configuration: imu.acc_scale[0] = 3.000000 is outside 0.500000 ... 2.000000");
  EXPECT_EQ(parseViveConfigJson(R"({"imu": [1, 2, 3]})").error(), "Vive configuration: imu is not an object");
  EXPECT_FALSE(parseViveConfigJson(R"({"imu": {}})")->imu.has_value());
}

// The device's own answers, replayed: 0x10 starts the read, 0x11 reports carry the padded stream, an empty one ends it.
TEST(ViveConfig, ADeviceWhoseFlashHoldsPaddingOpensWithItsScalesAndSaysSo) {
  std::vector<uint8_t> flash = zlibCompressed(kHeadsetJson);
  flash.insert(flash.end(), {0x00, 0x00});
  Capture capture;
  capture.device.path = "/dev/hidraw7";
  auto answer = [&](std::vector<uint8_t> payload) {
    CaptureRecord r;
    r.type = CaptureRecordType::FeatureGet;
    r.payload = std::move(payload);
    capture.records.push_back(r);
  };
  answer({kViveConfigStartReportId, 0});
  for (size_t at = 0; at < flash.size(); at += kViveConfigChunkMax) {
    const size_t n = std::min(kViveConfigChunkMax, flash.size() - at);
    std::vector<uint8_t> report{kViveConfigReadReportId, static_cast<uint8_t>(n)};
    report.insert(report.end(), flash.begin() + static_cast<std::ptrdiff_t>(at), flash.begin() + static_cast<std::ptrdiff_t>(at + n));
    report.resize(64);
    answer(report);
  }
  answer({kViveConfigReadReportId, 0});
  ReplayTransport transport(capture);
  const auto device = transport.open(capture.device.path);
  const ViveImuScales scales = readViveImuScales(*device);
  ASSERT_TRUE(scales.config.has_value());
  EXPECT_DOUBLE_EQ(scales.calibration.accel_bias.x, 0.12);
  const std::string line = scales.describe();
  EXPECT_NE(line.find("configuration of LHR-0000TEST (Utah MP), 2 bytes after its compressed stream's end ignored"), std::string::npos)
      << line;
}

}  // namespace
}  // namespace sosvr::hmd
