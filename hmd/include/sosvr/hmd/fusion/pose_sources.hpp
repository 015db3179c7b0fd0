#pragma once
// PoseSource implementations fed by device samples: IMU fusion + neck model + prediction, and a 6-DoF tracker.
// Samples arrive on a device thread (SampleSink) and are consumed when the renderer asks for a pose; only samples
// up to the asked time are used, so a replay is deterministic however far ahead its reader runs.
#include <deque>
#include <functional>
#include <mutex>
#include <optional>

#include "sosvr/core/study/pose_source.hpp"
#include "sosvr/hmd/drivers/driver.hpp"
#include "sosvr/hmd/fusion/imu_fusion.hpp"
#include "sosvr/hmd/fusion/neck_model.hpp"

namespace sosvr::hmd {

struct PredictionSettings {
  double max_prediction_s = 0.05;  ///< predict at most this far past the last sample (photon latency is ~20 ms)
  double stale_after_s = 0.1;      ///< no sample for this long: flag the pose stale and hold it still
};

/// Head orientation from an IMU, with the neck model's eye translation.
class ImuPoseSource : public PoseSource, public SampleSink {
 public:
  /// `originNs`: the host time that is second 0 of estimate().
  ImuPoseSource(int64_t originNs, ImuFusionSettings fusion = {}, PredictionSettings prediction = {},
                std::optional<NeckModel> neck = NeckModel{});

  void onImuSample(const ImuSample& sample) override;  ///< thread-safe
  PoseEstimate estimate(double seconds) override;

  /// Lets estimate() read ahead first (a replay): called with the asked host time until it returns false.
  void setFeeder(std::function<bool(int64_t untilNs)> feeder) { feeder_ = std::move(feeder); }
  ImuFusion fusion() const;

 private:
  int64_t originNs_;
  PredictionSettings prediction_;
  std::optional<NeckModel> neck_;
  mutable std::mutex mutex_;
  std::deque<ImuSample> pending_;
  ImuFusion fusion_;
  std::function<bool(int64_t)> feeder_;
};

/// Head pose from a 6-DoF tracker, extrapolated from the last two samples.
class TrackerPoseSource : public PoseSource, public SampleSink {
 public:
  explicit TrackerPoseSource(int64_t originNs, PredictionSettings prediction = {});

  void onTrackerSample(const TrackerSample& sample) override;  ///< thread-safe
  PoseEstimate estimate(double seconds) override;
  void setFeeder(std::function<bool(int64_t untilNs)> feeder) { feeder_ = std::move(feeder); }

 private:
  int64_t originNs_;
  PredictionSettings prediction_;
  std::mutex mutex_;
  std::deque<TrackerSample> pending_;
  std::optional<TrackerSample> previous_, last_;
  std::function<bool(int64_t)> feeder_;
};

}  // namespace sosvr::hmd
