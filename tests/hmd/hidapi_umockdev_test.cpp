// hidapi's hidraw backend against a fake Rift DK2 that umockdev emulates (tests/hmd/umockdev/): enumeration through
// udev, open, feature reports, and the Rift driver reading reports through a real DeviceSession. umockdev 0.17
// answers blocking reads from its script but never wakes poll(), so every read here blocks (timeout −1) for exactly
// as many reports as the script holds; timed reads are covered by the replay tests instead.
#include <cstdlib>

#include <gtest/gtest.h>

#include "sosvr/hmd/drivers/rift_packet.hpp"
#include "sosvr/hmd/transport/device_session.hpp"
#include "sosvr/hmd/transport/hidapi_transport.hpp"

namespace sosvr::hmd {
namespace {

class UnderUmockdev : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::getenv("UMOCKDEV_DIR")) GTEST_SKIP() << "not running under umockdev-run (install Debian's umockdev to run it)";
  }
};

TEST_F(UnderUmockdev, HidapiEnumeratesTheFakeRiftWithItsStrings) {
  HidapiTransport transport;
  const auto found = transport.enumerate(0x2833, 0x0021);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].path, "/dev/hidraw0");
  EXPECT_EQ(found[0].product, "Rift DK2");
  EXPECT_EQ(found[0].manufacturer, "Oculus VR, Inc.");
  EXPECT_EQ(found[0].serial, "UMOCK0001");
  EXPECT_EQ(found[0].interface_number, 0);
  const KnownDevice* known = findKnownDevice(found[0].vendor_id, found[0].product_id);
  ASSERT_NE(known, nullptr);
  EXPECT_STREQ(known->driver, "rift");
  EXPECT_TRUE(transport.enumerate(0x28de, 0x2000).empty());
}

TEST_F(UnderUmockdev, OpensReadsReportsAndExchangesFeatureReports) {
  HidapiTransport transport;
  auto device = transport.open("/dev/hidraw0");
  EXPECT_EQ(device->info().serial, "UMOCK0001");
  std::array<uint8_t, 32> feature{0x02};
  ASSERT_EQ(device->getFeatureReport(feature), 32u);
  EXPECT_EQ(feature[1], 0xAA);
  EXPECT_NO_THROW(device->sendFeatureReport(encodeRiftKeepAlive(0)));
  std::array<uint8_t, 64> buffer{};
  const ReadResult r = device->read(buffer, -1);
  ASSERT_EQ(r.status, ReadStatus::Report);
  ASSERT_EQ(r.size, 64u);
  const auto report = parseRiftSensorReport(buffer);
  ASSERT_TRUE(report) << report.error();
  EXPECT_EQ(report->total_sample_count, 2);
  EXPECT_EQ(report->timestamp_us, 1000u);
  EXPECT_NEAR(report->samples[0].accel_m_s2.y, 9.80665, 1e-4);
  EXPECT_NEAR(report->samples[1].gyro_rad_s.z, -0.25, 1e-4);
}

TEST_F(UnderUmockdev, TheRiftDriverRunsOnTheRealTransport) {
  HidapiTransport transport;
  struct Collect : SampleSink {
    std::vector<ImuSample> samples;
    void onImuSample(const ImuSample& s) override { samples.push_back(s); }
  } sink;
  DeviceSession session(transport, {"", 0x2833, 0x0021}, makeDriver("rift"), sink);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(session.step(-1), DeviceSession::Step::Report) << session.stats().last_error;
  EXPECT_EQ(session.stats().opens, 1u);  // opening sent the keep-alive (HIDIOCSFEATURE) successfully
  ASSERT_EQ(sink.samples.size(), 6u);
  EXPECT_EQ(session.driver().stats().dropped_samples, 0u);
  // Device time sets the spacing (1 ms); the script delivers reports 100 ms apart while their device clock says 2 ms,
  // so between reports the host-clock mapping may add its 100 ppm of elapsed host time (10 µs), never more.
  for (size_t i = 1; i < sink.samples.size(); ++i) {
    const int64_t step = sink.samples[i].timestamp_ns - sink.samples[i - 1].timestamp_ns;
    if (i % 2 == 1) {
      EXPECT_EQ(step, 1'000'000) << i;
    } else {
      EXPECT_GE(step, 1'000'000) << i;
      EXPECT_LE(step, 1'030'000) << i;
    }
  }
  EXPECT_NEAR(sink.samples.back().gyro_rad_s.y, 0.5, 1e-4);
}

}  // namespace
}  // namespace sosvr::hmd
