// Fusion, prediction and the neck model on synthetic IMU data with known truth.
#include <random>

#include <gtest/gtest.h>

#include "sosvr/hmd/fusion/imu_fusion.hpp"
#include "sosvr/hmd/fusion/neck_model.hpp"
#include "sosvr/hmd/fusion/pose_sources.hpp"

namespace sosvr::hmd {
namespace {

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

double tiltError(const glm::dquat& estimate, const glm::dquat& truth) {
  const glm::dvec3 up(0.0, 1.0, 0.0);
  return angleBetween(glm::conjugate(estimate) * up, glm::conjugate(truth) * up);
}

// Heading error: the rotation from truth to estimate, about the world vertical.
double headingError(const glm::dquat& estimate, const glm::dquat& truth) {
  const glm::dvec3 fe = estimate * glm::dvec3(0, 0, -1), ft = truth * glm::dvec3(0, 0, -1);
  return std::abs(std::remainder(std::atan2(-fe.x, -fe.z) - std::atan2(-ft.x, -ft.z), 2 * M_PI));
}

// The true head, turned by a body-frame rate held for `dt`: q ⊗ (cos(θ/2), sin(θ/2) ω̂), θ = |ω| dt, its product
// written out here so that the truth does not come from predictOrientation, the function the fusion steps with.
glm::dquat turnedInItsOwnFrame(const glm::dquat& q, const glm::dvec3& omega, double dt) {
  const double theta = glm::length(omega) * dt;
  if (theta == 0.0) return q;
  const glm::dvec3 v = omega / glm::length(omega) * std::sin(theta / 2);
  const double w = std::cos(theta / 2);
  // Hamilton product q ⊗ (w, v).
  const glm::dvec3 qv(q.x, q.y, q.z);
  const glm::dvec3 xyz = q.w * v + w * qv + glm::cross(qv, v);
  const glm::dquat product(q.w * w - glm::dot(qv, v), xyz.x, xyz.y, xyz.z);
  return glm::normalize(product);
}

ImuSample sampleAt(int64_t ns, const glm::dquat& truth, const glm::dvec3& omega) {
  return {ns, glm::conjugate(truth) * glm::dvec3(0.0, kGravity, 0.0), omega};
}

TEST(ImuFusion, ConvergesToGravityFromATiltedStart) {
  ImuFusionSettings settings;
  settings.initialize_from_accel = false;  // start at identity while the head is pitched 30° and rolled 20°
  ImuFusion fusion(settings);
  const glm::dquat truth = glm::angleAxis(0.5236, glm::dvec3(1, 0, 0)) * glm::angleAxis(0.349, glm::dvec3(0, 0, 1));
  double errorAt2s = 0.0;
  for (int i = 0; i <= 1000 * 4; ++i) {
    fusion.update(sampleAt(int64_t{i} * 1'000'000, truth, glm::dvec3(0.0)));
    if (i == 2000) errorAt2s = tiltError(fusion.orientation(), truth);
  }
  EXPECT_LT(tiltError(glm::dquat(1, 0, 0, 0), truth), 0.7);  // it did start far off
  EXPECT_LT(errorAt2s, 1e-3);                                   // fast warm-up gain: e^(−8·1.5) of 36°
  EXPECT_LT(tiltError(fusion.orientation(), truth), 1e-4);
}

TEST(ImuFusion, StartsLevelFromTheFirstGravitySample) {
  ImuFusion fusion;
  const glm::dquat truth = glm::angleAxis(-0.7, glm::normalize(glm::dvec3(1, 0, 1)));
  fusion.update(sampleAt(0, truth, glm::dvec3(0.0)));
  EXPECT_LT(tiltError(fusion.orientation(), truth), 1e-9);
}

struct DriftRun {
  double worstTiltAtRest = 0.0;
  double worstHeading = 0.0;  ///< the largest heading error at any time of the run
  double finalHeading = 0.0;
  glm::dvec3 bias{0.0};
};

// Ten minutes of a seated viewer at 500 Hz: still for 2–5 s, then a 1–3 s head turn of up to 1.5 rad/s about a
// random axis (mostly yaw), with gyro bias (0.02, −0.015, 0.01) rad/s (≈ 1.6 °/s), gyro noise 0.004 rad/s, accel
// noise 0.03 m/s² and 0.5 m/s² of extra linear acceleration while moving.
DriftRun runTenMinutes(const ImuFusionSettings& settings) {
  std::mt19937 random(42);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const glm::dvec3 bias(0.02, -0.015, 0.01);
  ImuFusion fusion(settings);
  glm::dquat truth(1.0, 0.0, 0.0, 0.0);
  DriftRun run;
  const double dt = 0.002;
  int64_t ns = 0;
  double t = 0.0;
  bool moving = false;
  double segmentEnd = 3.0, segmentStart = 0.0;
  glm::dvec3 axis(0.0, 1.0, 0.0);
  double peak = 0.0;
  while (t < 600.0) {
    if (t >= segmentEnd) {
      moving = !moving;
      segmentStart = t;
      segmentEnd = t + (moving ? 1.0 + 2.0 * uniform(random) : 2.0 + 3.0 * uniform(random));
      axis = glm::normalize(glm::dvec3(0.3 * gauss(random), 1.0, 0.3 * gauss(random)));
      peak = (uniform(random) * 2.0 - 1.0) * 1.5;
      // Keep the head near level: turn back toward upright when pitched or rolled far.
      if (tiltError(truth, glm::dquat(1, 0, 0, 0)) > 0.5) axis = glm::dvec3(0, 1, 0);
    }
    glm::dvec3 omega(0.0), linear(0.0);
    if (moving) {
      const double phase = (t - segmentStart) / (segmentEnd - segmentStart);
      omega = axis * (peak * std::sin(M_PI * phase) * std::sin(M_PI * phase));
      linear = glm::dvec3(gauss(random), gauss(random), gauss(random)) * 0.5;
    }
    truth = turnedInItsOwnFrame(truth, omega, dt);
    t += dt;
    ns += 2'000'000;
    ImuSample s = sampleAt(ns, truth, omega + bias);
    s.gyro_rad_s += glm::dvec3(gauss(random), gauss(random), gauss(random)) * 0.004;
    s.accel_m_s2 += glm::dvec3(gauss(random), gauss(random), gauss(random)) * 0.03 + linear;
    fusion.update(s);
    run.worstHeading = std::max(run.worstHeading, headingError(fusion.orientation(), truth));
    if (!moving && t - segmentStart > 1.5) run.worstTiltAtRest = std::max(run.worstTiltAtRest, tiltError(fusion.orientation(), truth));
  }
  run.finalHeading = headingError(fusion.orientation(), truth);
  run.bias = fusion.gyroBias();
  return run;
}

TEST(ImuFusion, HoldsDriftUnderBoundsOverTenMinutesWithGyroBias) {
  const DriftRun run = runTenMinutes({});
  // Heading is unobservable from gravity: only the bias learnt at rest holds it. Measured: worst 1.06° at any time
  // (most of it in the first half second, before the first rest is recognised), 0.28° at the end, tilt 0.09° at
  // rest, bias within 1e-4 rad/s. Uncorrected, the bias alone would turn the heading by 6 rad in the 10 minutes.
  EXPECT_LT(run.worstHeading, 1.5 * M_PI / 180.0);
  EXPECT_LT(run.finalHeading, 1.0 * M_PI / 180.0);
  EXPECT_LT(run.worstTiltAtRest, 0.25 * M_PI / 180.0);
  EXPECT_NEAR(run.bias.x, 0.02, 3e-4);
  EXPECT_NEAR(run.bias.y, -0.015, 3e-4);
  EXPECT_NEAR(run.bias.z, 0.01, 3e-4);

  // The same run without bias learning drifts by far more: the bound above is the estimator's doing.
  ImuFusionSettings noLearning;
  noLearning.rest_seconds = 1e9;
  const DriftRun drifting = runTenMinutes(noLearning);
  EXPECT_GT(drifting.worstHeading, 10.0 * M_PI / 180.0);
}

TEST(Prediction, IsExactForAConstantRate) {
  const glm::dquat start = glm::angleAxis(0.3, glm::normalize(glm::dvec3(1, 2, 3)));
  const glm::dvec3 omega(0.4, -1.2, 2.0);
  glm::dquat stepped = start;
  for (int i = 0; i < 1000; ++i) stepped = predictOrientation(stepped, omega, 1e-4);
  EXPECT_NEAR(std::abs(glm::dot(stepped, predictOrientation(start, omega, 0.1))), 1.0, 1e-12);
}

// The gyro measures the rate in the head's frame, so a prediction turns the head about its own axes. Pitched down,
// then rolling about its own line of sight (head -z): the line of sight stays where it is and the head's up turns
// by the angle rolled. Turned about the world's -z instead (the other composition), the line of sight would swing.
TEST(Prediction, TurnsAboutTheHeadsOwnAxes) {
  const glm::dquat start = glm::angleAxis(-0.5, glm::dvec3(1, 0, 0)) * glm::angleAxis(0.4, glm::dvec3(0, 1, 0));
  const glm::dvec3 forward(0, 0, -1), up(0, 1, 0);
  const glm::dquat predicted = predictOrientation(start, glm::dvec3(0.0, 0.0, -1.5), 0.2);  // 0.3 rad of roll
  EXPECT_LT(glm::length(predicted * forward - start * forward), 1e-12);
  EXPECT_NEAR(angleBetween(predicted * up, start * up), 0.3, 1e-12);
  const glm::dquat inTheWorldsFrame = glm::angleAxis(0.3, glm::dvec3(0, 0, -1)) * start;
  EXPECT_GT(glm::length(inTheWorldsFrame * forward - start * forward), 0.1);  // the test tells the two apart
  // The same for a rate about all three axes at once, against the test's own product.
  const glm::dvec3 omega(0.7, -1.1, 0.4);
  EXPECT_NEAR(std::abs(glm::dot(predictOrientation(start, omega, 0.25), turnedInItsOwnFrame(start, omega, 0.25))), 1.0, 1e-12);
}

TEST(Prediction, ErrorStaysWithinHalfTheAngularAccelerationTimesTheHorizonSquared) {
  // Yaw θ(t) = A sin(2πft): predicting h ahead from the rate at t misses by at most ½·α_max·h².
  const double A = 0.5, f = 1.0, h = 0.020;
  const double w = 2 * M_PI * f, alphaMax = A * w * w;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.0005;
    const glm::dquat now = glm::angleAxis(A * std::sin(w * t), glm::dvec3(0, 1, 0));
    const glm::dquat later = glm::angleAxis(A * std::sin(w * (t + h)), glm::dvec3(0, 1, 0));
    const glm::dquat predicted = predictOrientation(now, {0.0, A * w * std::cos(w * t), 0.0}, h);
    worst = std::max(worst, 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(predicted, later)))));
  }
  EXPECT_LE(worst, 0.5 * alphaMax * h * h + 1e-9);
  EXPECT_GT(worst, 0.25 * alphaMax * h * h);  // and the bound is tight, not vacuous
}

TEST(ImuPoseSource, PredictsToTheAskedTimeButNotBeyondItsHorizon) {
  ImuPoseSource source(0, {}, {0.05, 0.1}, std::nullopt);
  const glm::dvec3 omega(0.0, 1.0, 0.0);
  for (int i = 0; i <= 100; ++i) source.onImuSample({int64_t{i} * 1'000'000, {0.0, kGravity, 0.0}, omega});
  // Last sample at 0.1 s, orientation ≈ 0.1 rad of yaw; asked at 0.12 s, 20 ms of prediction.
  const PoseEstimate near = source.estimate(0.12);
  EXPECT_FALSE(near.stale);
  EXPECT_NEAR(2.0 * std::atan2(near.pose.orientation.y, near.pose.orientation.w), 0.12, 1e-6);
  const PoseEstimate late = source.estimate(1.0);  // 0.9 s without data: held at 50 ms of prediction, stale
  EXPECT_TRUE(late.stale);
  EXPECT_NEAR(2.0 * std::atan2(late.pose.orientation.y, late.pose.orientation.w), 0.15, 1e-6);
}

TEST(ImuPoseSource, UsesOnlySamplesUpToTheAskedTime) {
  ImuPoseSource source(0, {}, {}, std::nullopt);
  for (int i = 0; i <= 1000; ++i) source.onImuSample({int64_t{i} * 1'000'000, {0.0, kGravity, 0.0}, {0.0, 1.0, 0.0}});
  const PoseEstimate e = source.estimate(0.5);
  EXPECT_NEAR(2.0 * std::atan2(e.pose.orientation.y, e.pose.orientation.w), 0.5, 1e-6);
}

TEST(NeckModel, RotationAloneMovesTheEyes) {
  const NeckModel neck;
  EXPECT_EQ(neck.eyeOffset(glm::dquat(1, 0, 0, 0)), glm::dvec3(0.0));
  // Looking 90° left swings the eyes from 8.05 cm in front of the pivot to 8.05 cm to its left.
  const glm::dvec3 left = neck.eyeOffset(glm::angleAxis(M_PI / 2, glm::dvec3(0, 1, 0)));
  EXPECT_NEAR(left.x, -0.0805, 1e-12);
  EXPECT_NEAR(left.y, 0.0, 1e-12);
  EXPECT_NEAR(left.z, 0.0805, 1e-12);
  // Pitching down 30° lowers and advances the eyes by a few centimetres.
  const glm::dvec3 down = neck.eyeOffset(glm::angleAxis(-M_PI / 6, glm::dvec3(1, 0, 0)));
  EXPECT_LT(down.y, -0.03);
}

}  // namespace
}  // namespace sosvr::hmd
