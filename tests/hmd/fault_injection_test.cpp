// HID fault injection (FaultTransport over a replayed capture): reports cut short, garbage floods, a stall of
// seconds, and the device vanishing mid-report to return at another path. The pose source must keep predicting,
// flag the stale pose, reconnect, and never jump; a recording in progress must stay readable throughout.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "hmd/hmd_test_util.hpp"
#include "sosvr/hmd/fusion/pose_sources.hpp"
#include "sosvr/hmd/transport/device_session.hpp"
#include "sosvr/hmd/transport/fault_transport.hpp"
#include "sosvr/hmd/transport/recording_transport.hpp"
#include "sosvr/hmd/transport/replay_transport.hpp"

namespace sosvr::hmd {
namespace {

using test::kYawRate;
using test::yawOf;
constexpr int64_t kMs = 1'000'000;

/// A Rift turning steadily for 6 s: reports of two 1 kHz samples at 500 Hz.
Capture steadyTurn() {
  Capture c;
  c.device = test::riftDevice();
  const test::RiftSampleValues turning{{0.0, 9.80665, 0.0}, {0.0, kYawRate, 0.0}};
  for (int k = 0; k < 3000; ++k)
    test::addRecord(c, CaptureRecordType::InputReport, int64_t{k + 1} * 2 * kMs,
                    test::riftReport(static_cast<uint16_t>(2 * (k + 1)), static_cast<uint32_t>(k) * 2000u, {turning, turning}));
  return c;
}

TEST(FaultInjection, PoseSurvivesShortReadsGarbageAStallAndAVanishWithoutJumping) {
  ReplayTransport replay(steadyTurn());
  FaultTransport faults(replay, {{FaultKind::ShortReads, 1000 * kMs, 1200 * kMs, "", 0},
                                 {FaultKind::Garbage, 1500 * kMs, 1800 * kMs, "", 0},
                                 {FaultKind::Stall, 2000 * kMs, 3500 * kMs, "", 0},
                                 {FaultKind::Vanish, 4000 * kMs, 4300 * kMs, "/dev/hidraw9", 2}});
  const test::ScratchFolder scratch;
  const auto recordPath = scratch.path() / "faulted.soshid";
  std::filesystem::remove(recordPath);
  RecordingTransport recorder(faults, recordPath.string());
  ImuPoseSource pose(0, {}, {}, std::nullopt);
  DeviceSession session(recorder, DeviceMatch{"/dev/hidraw3"}, makeDriver("rift"), pose);
  pose.setFeeder([&](int64_t) { return stepReplay(session); });

  double previous = 0.0, largestStep = 0.0;
  std::map<int, double> yawAt;  // by frame
  int stale = 0;
  for (int f = 1; f < 6 * 90; ++f) {
    const double t = f / 90.0;
    const PoseEstimate e = pose.estimate(t);
    const double yaw = yawOf(e.pose.orientation);
    if (f > 1) largestStep = std::max(largestStep, std::abs(std::remainder(yaw - previous, 2 * M_PI)));
    previous = yaw;
    stale += e.stale;
    // No usable report for longer than stale_after_s (0.1 s): every report cut short, the stall, the vanish.
    if ((t > 1.12 && t < 1.2) || (t > 2.15 && t < 3.45) || (t > 4.15 && t < 4.25)) {
      EXPECT_TRUE(e.stale) << t;
    }
    // Garbage reports are refused one by one; the good ones between them keep the pose fresh.
    if ((t > 0.1 && t < 1.08) || (t > 1.25 && t < 1.95) || (t > 3.6 && t < 3.95) || t > 4.45) {
      EXPECT_FALSE(e.stale) << t;
    }
    if (t < 1.0) {
      EXPECT_NEAR(yaw, kYawRate * t, 5e-3) << t;
    }
    yawAt[f] = yaw;
  }
  // The turn gives 0.5/90 rad per frame; no fault makes anything larger happen.
  EXPECT_LT(largestStep, kYawRate / 90.0 * 1.25);
  EXPECT_GT(stale, 100);
  // Back after each outage, the pose follows the turn at its rate again, through the garbage too (what was turned
  // while silent is lost: an IMU has no absolute heading).
  auto turned = [&](int from, int to) { return std::remainder(yawAt[to] - yawAt[from], 2 * M_PI); };
  EXPECT_NEAR(turned(113, 175), kYawRate * 62 / 90.0, 3e-3);  // 1.26 s to 1.94 s, garbage from 1.5 s to 1.8 s
  EXPECT_NEAR(turned(324, 351), kYawRate * 27 / 90.0, 3e-3);  // 3.6 s to 3.9 s
  EXPECT_NEAR(turned(414, 531), kYawRate * 117 / 90.0, 3e-3);  // 4.6 s to 5.9 s

  const FaultStats injected = faults.stats();
  EXPECT_EQ(injected.cut, 100u);      // 0.2 s of 500 Hz reports
  EXPECT_EQ(injected.garbage, 150u);  // 0.3 s
  EXPECT_EQ(injected.stalled, 750u);  // 1.5 s
  EXPECT_EQ(injected.vanished, 1u);
  const DriverStats& driver = session.driver().stats();
  EXPECT_GE(driver.malformed + driver.other_reports, injected.cut + injected.garbage - 1);
  EXPECT_EQ(session.stats().opens, 2u);
  EXPECT_EQ(session.stats().disconnects, 1u);
  EXPECT_EQ(session.device().path, "/dev/hidraw9");  // found again where it came back

  // The recording, read while it is still being written (as after a kill): every record, the last one complete.
  const Capture recorded = readCaptureFile(recordPath.string(), CaptureTail::Strict);
  EXPECT_EQ(recorded.records.size(), recorder.records());
  size_t inputs = 0, reconnects = 0;
  for (const auto& r : recorded.records) {
    inputs += r.type == CaptureRecordType::InputReport;
    reconnects += r.type == CaptureRecordType::Reconnect;
  }
  EXPECT_EQ(reconnects, 1u);
  EXPECT_GE(inputs, 3000u - 750u - 150u);  // all that reached the session, garbage included
}

TEST(FaultInjection, AVanishedDeviceThatNeverReturnsEndsTheReplayAndFreezesThePose) {
  ReplayTransport replay(steadyTurn());
  FaultTransport faults(replay, {{FaultKind::Vanish, 1000 * kMs, 6100 * kMs, "", 1000}});
  ImuPoseSource pose(0, {}, {}, std::nullopt);
  DeviceSession session(faults, DeviceMatch{"/dev/hidraw3"}, makeDriver("rift"), pose);
  pose.setFeeder([&](int64_t) { return stepReplay(session); });
  const double before = yawOf(pose.estimate(0.99).pose.orientation);
  const PoseEstimate later = pose.estimate(3.0);
  EXPECT_TRUE(later.stale);
  EXPECT_NEAR(std::remainder(yawOf(later.pose.orientation) - before, 2 * M_PI), 0.0, kYawRate * 0.06);  // held
  EXPECT_FALSE(session.connected());
}

}  // namespace
}  // namespace sosvr::hmd
