// Drivers and device sessions over replayed captures: timestamp wrap, dropped samples, keep-alives, unplug and
// replug at a new path without the pose jumping, and shutdown that never blocks.
#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "hmd/hmd_test_util.hpp"
#include "sosvr/hmd/drivers/tracker_packet.hpp"
#include "sosvr/hmd/fusion/hmd_pose_source.hpp"
#include "sosvr/hmd/transport/device_session.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"

namespace sosvr::hmd {
namespace {

using test::kYawRate;
using test::yawOf;
constexpr uint32_t kWrapStartUs = 0xFFFFFFFFu - 1'500'000u;  // the µs counter wraps 1.5 s in

/// A Rift turning at a constant rate for 5 s: reports of two 1 kHz samples at 500 Hz, the timestamp wrapping at
/// 1.5 s, one report lost at 2 s, unplugged from 3.0 s to 3.5 s and back at /dev/hidraw7 with its counters restarted.
Capture turningRift() {
  Capture c;
  c.device = test::riftDevice();
  const test::RiftSampleValues turning{{0.0, 9.80665, 0.0}, {0.0, kYawRate, 0.0}};
  uint16_t count = 0;
  uint32_t deviceUs = kWrapStartUs;
  for (int k = 0; k < 2500; ++k) {
    const int64_t sampleNs = int64_t{k} * 2'000'000;
    if (k == 1500) {
      test::addRecord(c, CaptureRecordType::Disconnect, sampleNs);
      continue;
    }
    if (k > 1500 && k < 1750) continue;
    if (k == 1750) {
      CaptureRecord back;
      back.type = CaptureRecordType::Reconnect;
      back.time_ns = sampleNs;
      back.device = test::riftDevice("/dev/hidraw7");
      c.records.push_back(back);
      count = 0;
      deviceUs = 0;
    }
    count = static_cast<uint16_t>(count + 2);
    const uint32_t firstUs = deviceUs;
    deviceUs += 2000;
    if (k == 1000) continue;  // lost on the bus
    test::addRecord(c, CaptureRecordType::InputReport, sampleNs + 2'000'000, test::riftReport(count, firstUs, {turning, turning}));
  }
  return c;
}

struct Collect : SampleSink {
  std::vector<ImuSample> samples;
  void onImuSample(const ImuSample& s) override { samples.push_back(s); }
};

TEST(RiftDriver, UnwrapsTimestampsCountsDropsAndSendsKeepAlives) {
  ReplayTransport replay(turningRift());
  Collect sink;
  DeviceSession session(replay, {"", 0x2833, 0x0021}, makeDriver("rift"), sink);
  while (session.step(0) != DeviceSession::Step::Ended) {
  }
  const DriverStats& stats = session.driver().stats();
  EXPECT_EQ(stats.dropped_samples, 2u);
  EXPECT_EQ(stats.malformed, 0u);
  EXPECT_EQ(session.stats().opens, 2u);
  EXPECT_EQ(session.stats().disconnects, 1u);
  // Sample times increase through the wrap, 1 ms apart except across the lost report and the unplug.
  ASSERT_GT(sink.samples.size(), 3000u);
  for (size_t i = 1; i < sink.samples.size(); ++i) {
    const int64_t step = sink.samples[i].timestamp_ns - sink.samples[i - 1].timestamp_ns;
    ASSERT_GT(step, 0) << i;
    if (i < 1400) {
      EXPECT_EQ(step, 1'000'000) << i;  // the first 1.4 s
    }
  }
  int64_t largestBeforeUnplug = 0;
  for (size_t i = 1; i < 2 * 1499 - 2; ++i)
    largestBeforeUnplug = std::max(largestBeforeUnplug, sink.samples[i].timestamp_ns - sink.samples[i - 1].timestamp_ns);
  EXPECT_EQ(largestBeforeUnplug, 3'000'000);  // the lost report's two samples
  // Keep-alives: one at each open, then again before 3 s have passed.
  const auto sent = replay.sentReports();
  ASSERT_GE(sent.size(), 3u);
  for (const auto& r : sent) EXPECT_EQ(r.payload[0], kRiftKeepAliveReportId);
  EXPECT_LE(sent[1].time_ns - sent[0].time_ns, 3'005'000'000);
}

TEST(RiftDriver, TimestampsAcrossTheWrapAreContinuous) {
  // Isolate the wrap: samples from 1.4 s to 1.6 s of device time.
  ReplayTransport replay(turningRift());
  Collect sink;
  DeviceSession session(replay, {"/dev/hidraw3"}, makeDriver("rift"), sink);
  while (session.step(0) != DeviceSession::Step::Ended) {
  }
  for (size_t i = 1400; i < 1600; ++i) EXPECT_EQ(sink.samples[i].timestamp_ns - sink.samples[i - 1].timestamp_ns, 1'000'000) << i;
}

TEST(HmdPoseSource, ReplayFollowsTheTurnAndSurvivesAnUnplugWithoutJumping) {
  const test::ScratchFolder scratch;
  const auto path = scratch.path() / "turning.soshid";
  test::writeCapture(turningRift(), path);
  HmdSourceOptions options;
  options.neck_model = false;
  auto source = HmdPoseSource::open("replay:" + path.string(), options);
  EXPECT_NE(source->description().find("rift replay of"), std::string::npos);
  double previousYaw = 0.0;
  double largestStep = 0.0;
  int staleFrames = 0;
  for (int f = 1; f < 5 * 90; ++f) {
    const double t = f / 90.0;
    const PoseEstimate e = source->estimate(t);
    const double yaw = yawOf(e.pose.orientation);
    if (t > 0.05 && t < 2.95) {
      EXPECT_NEAR(yaw, std::remainder(kYawRate * t, 2 * M_PI), 3e-3) << t;
    }
    if (f > 1) largestStep = std::max(largestStep, std::abs(std::remainder(yaw - previousYaw, 2 * M_PI)));
    previousYaw = yaw;
    staleFrames += e.stale;
    if (t > 3.15 && t < 3.45) {
      EXPECT_TRUE(e.stale) << t;
    }
    if (t > 3.6) {
      EXPECT_FALSE(e.stale) << t;
    }
  }
  // The turn gives 0.5/90 rad per frame; nothing larger happens, not at the wrap, the lost report, or the replug.
  EXPECT_LT(largestStep, kYawRate / 90.0 * 1.25);
  EXPECT_GT(staleFrames, 20);
  EXPECT_EQ(source->driverStats().dropped_samples, 2u);
  EXPECT_EQ(source->sessionStats().opens, 2u);
}

std::string openError(const std::string& spec) {
  try {
    HmdPoseSource::open(spec);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A Vive headset's capture with no records yet.
Capture viveCapture() {
  Capture vive;
  vive.device.path = "/dev/hidraw2";
  vive.device.vendor_id = 0x28de;
  vive.device.product_id = 0x2000;
  return vive;
}

TEST(HmdPoseSource, BadSpecsAndCapturesSayWhat) {
  EXPECT_EQ(openError("usb:3"), "--hmd 'usb:3': expected replay:FILE, device or device:PATH");
  EXPECT_EQ(openError("replay:/nonexistent/x.soshid"), "/nonexistent/x.soshid: cannot open capture file");
  Capture unknown;
  unknown.device.path = "/dev/hidraw1";
  unknown.device.vendor_id = 0x1234;
  unknown.device.product_id = 0x5678;
  const test::ScratchFolder scratch;
  const auto path = scratch.path() / "unknown.soshid";
  test::writeCapture(unknown, path);
  EXPECT_EQ(openError("replay:" + path.string()), "no driver knows device 1234:5678 (give --driver rift, vive, tracker or watchman)");
  // A Vive capture whose range report is malformed: the device said something wrong, and the message says what.
  Capture vive = viveCapture();
  test::addRecord(vive, CaptureRecordType::FeatureGet, 0, {0x01, 5, 1});
  test::writeCapture(vive, path);
  EXPECT_EQ(openError("replay:" + path.string()), "replay:" + path.string() + ": /dev/hidraw2: Vive range modes 5/1 are outside 0 ... 4");
}

TEST(HmdPoseSource, AViveThatDoesNotSayItsRangesOpensWithTheDefaultAndSaysSo) {
  const test::ScratchFolder scratch;
  const auto path = scratch.path() / "vive.soshid";
  test::writeCapture(viveCapture(), path);
  const auto source = HmdPoseSource::open("replay:" + path.string());
  const std::string calibration = source->driverStats().calibration;
  EXPECT_EQ(calibration.find("ranges ±500 °/s, ±4 g (feature report 1 not answered: the default"), 0u) << calibration;
  EXPECT_NE(calibration.find("no configuration read (feature report 16 not answered): uncalibrated"), std::string::npos) << calibration;
}

/// A device that never sends anything and makes every read wait its whole timeout (a stalled headset). It counts
/// the reads begun, and those begun after `stopping` was raised.
class StalledTransport : public HidTransport {
 public:
  std::atomic<int> reads{0}, readsAfterStopping{0};
  std::atomic<bool> stopping{false};

  std::vector<HidDeviceInfo> enumerate(uint16_t, uint16_t) override { return {test::riftDevice()}; }
  using HidTransport::open;
  std::unique_ptr<HidDevice> open(const std::string&) override {
    struct Stalled : HidDevice {
      explicit Stalled(StalledTransport& t) : transport(t) {}
      StalledTransport& transport;
      HidDeviceInfo info_ = test::riftDevice();
      const HidDeviceInfo& info() const override { return info_; }
      ReadResult read(std::span<uint8_t>, int timeoutMs) override {
        ++transport.reads;
        if (transport.stopping) ++transport.readsAfterStopping;
        std::this_thread::sleep_for(std::chrono::milliseconds(timeoutMs < 0 ? 1000 : timeoutMs));
        return {ReadStatus::Timeout, 0, steadyNowNs()};
      }
      size_t getFeatureReport(std::span<uint8_t>) override { return 0; }
      void sendFeatureReport(std::span<const uint8_t>) override {}
    };
    return std::make_unique<Stalled>(*this);
  }
};

// Waits until `done` holds, for at most `limit` (which only a hang reaches); returns whether it did.
template <class Condition>
bool waitFor(Condition done, std::chrono::seconds limit = std::chrono::seconds(60)) {
  const auto start = std::chrono::steady_clock::now();
  while (!done()) {
    if (std::chrono::steady_clock::now() - start > limit) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(DeviceThread, StopsPromptlyWhetherTheDeviceStallsOrIsGone) {
  StalledTransport stalled;
  Collect sink;
  {
    DeviceThread thread(std::make_unique<DeviceSession>(stalled, DeviceMatch{"", 0x2833, 0x0021}, makeDriver("rift"), sink));
    ASSERT_TRUE(waitFor([&] { return stalled.reads >= 2; })) << "the thread never read the device";
    // Promptly, counted rather than timed: stop() waits out the read under way and starts no other (one may begin
    // between raising the flag here and stop() raising its own).
    stalled.stopping = true;
    thread.stop();
    EXPECT_LE(stalled.readsAfterStopping, 1);
    EXPECT_TRUE(thread.stats().connected);
  }
  // Unplugged for good: the thread polls for the device's return and still stops at once.
  Capture gone = turningRift();
  gone.records.resize(1500);  // ends with the unplug (record 1499), no Reconnect
  ReplayTransport replay(gone);
  DeviceThread thread(std::make_unique<DeviceSession>(replay, DeviceMatch{"/dev/hidraw3"}, makeDriver("rift"), sink));
  ASSERT_TRUE(waitFor([&] { return thread.stats().disconnects > 0; })) << "the unplug never reached the thread";
  EXPECT_EQ(thread.stats().disconnects, 1u);
  // Polling for the device's return (every 100 ms) does not hold up stop(): 10 s, a hundred polls, only a hang takes.
  const auto start = std::chrono::steady_clock::now();
  thread.stop();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_TRUE(thread.fatalError().empty());
}

}  // namespace
}  // namespace sosvr::hmd

namespace sosvr::hmd {
namespace {

/// A generic tracker moving along +x at 0.5 m/s and turning at 0.2 rad/s, reporting at 100 Hz for 2 s; report 50
/// is lost, report 120 arrives twice, and report 150 has no valid position.
Capture movingTracker() {
  Capture c;
  c.device.path = "/dev/hidraw5";
  c.device.vendor_id = 0x1209;
  c.device.product_id = 0x0001;
  c.device.product = "DIY tracker";
  for (int k = 0; k < 200; ++k) {
    if (k == 50) continue;
    TrackerReport r;
    r.flags = kTrackerPositionValid | kTrackerOrientationValid;
    if (k == 150) r.flags = kTrackerOrientationValid;
    r.sequence = static_cast<uint16_t>(65500 + k);  // wraps at report 36
    r.timestamp_us = 5'000'000 + static_cast<uint64_t>(k) * 10'000;
    const double t = k * 0.01;
    r.pose = makePose({0.5 * t, 1.2, 0.0}, glm::angleAxis(0.2 * t, glm::dvec3(0, 1, 0)));
    const auto bytes = encodeTrackerReport(r);
    const int64_t received = int64_t{k} * 10'000'000 + 500'000;
    test::addRecord(c, CaptureRecordType::InputReport, received, {bytes.begin(), bytes.end()});
    if (k == 120) test::addRecord(c, CaptureRecordType::InputReport, received + 100'000, {bytes.begin(), bytes.end()});
  }
  return c;
}

TEST(TrackerPoseSource, FollowsAndExtrapolatesTheTrackerThroughDropsRepeatsAndInvalidParts) {
  const test::ScratchFolder scratch;
  const auto path = scratch.path() / "tracker.soshid";
  test::writeCapture(movingTracker(), path);
  auto source = HmdPoseSource::open("replay:" + path.string());
  EXPECT_NE(source->description().find("tracker replay"), std::string::npos) << source->description();
  double worstPosition = 0.0, worstAngle = 0.0;
  for (int f = 1; f < 170; ++f) {
    const double t = f / 90.0;  // between reports: the source extrapolates from the last two
    const PoseEstimate e = source->estimate(t);
    ASSERT_FALSE(e.stale) << t;
    // Reports carry the device time of their pose; the first arrived 0.5 ms after it was taken.
    const double truthT = t - 0.0005;
    worstPosition = std::max(worstPosition, glm::length(e.pose.position - glm::dvec3(0.5 * truthT, 1.2, 0.0)));
    const glm::dquat truth = glm::angleAxis(0.2 * truthT, glm::dvec3(0, 1, 0));
    worstAngle = std::max(worstAngle, 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(e.pose.orientation, truth)))));
  }
  // Constant velocity is extrapolated exactly; float32 in the report limits it to about 1e-6. Around the invalid
  // position the last valid one is held for one report (10 ms at 0.5 m/s: 5 mm).
  EXPECT_LT(worstPosition, 5.5e-3);
  EXPECT_LT(worstAngle, 1e-5);
  EXPECT_TRUE(source->estimate(2.5).stale);  // 0.5 s after the last report
  const DriverStats stats = source->driverStats();
  EXPECT_EQ(stats.dropped_samples, 1u);  // the lost report, across the sequence wrap too
  EXPECT_EQ(stats.reports, 200u);        // 199 distinct and one repeat …
  EXPECT_EQ(stats.samples, 199u);        // … which delivers nothing
}

}  // namespace
}  // namespace sosvr::hmd
