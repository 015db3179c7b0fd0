#pragma once
// Playing a study plan for one subject (sosvr study run): per trial stimulus A for 10 s, 1.5 s rest, stimulus B for
// 10 s, then a rating. Each stimulus records the head trajectory at 90 Hz with the position reset to the origin at
// its start and the orientation kept, as in the paper.
#include <functional>
#include <vector>

#include "sosvr/core/pose_source.hpp"
#include "sosvr/core/study.hpp"
#include "sosvr/core/trajectory.hpp"

namespace sosvr {

/// Head poses over session time, interpolated from samples (position linearly, orientation by slerp); loops when
/// the session outlasts the samples.
class TrajectoryPoseSource : public PoseSource {
 public:
  /// Throws sosvr::Error for fewer than two samples or a non-increasing time.
  explicit TrajectoryPoseSource(std::vector<TrajectorySample> samples);
  Pose poseAt(double seconds) const;
  PoseEstimate estimate(double seconds) override { return {poseAt(seconds), false}; }

 private:
  std::vector<TrajectorySample> samples_;
};

inline constexpr double kTrajectoryRate = 90.0;

/// One recorded stimulus.
struct StimulusRecord {
  StudyTrial trial;
  bool first = true;  ///< stimulus A (first) or B (second) of the trial
  int mode = 1;
  std::vector<TrajectorySample> trajectory;  ///< 900 samples, t from 0, position relative to the stimulus start
};

struct SessionResult {
  std::vector<StudyRating> ratings;
  std::vector<StimulusRecord> stimuli;
};

/// Runs `trials` (one subject's, in order). `rate` answers the rating screen (−3 … +3; anything else is asked again,
/// up to three times, then the session stops with sosvr::Error). `onFrame(record, frameIndex)` sees every recorded
/// frame (renderers hook in here). `waitUntil(sessionSeconds)`, when given, is called before each frame is sampled:
/// a live pose source (a headset) needs the session to run in real time; a recorded one does not.
SessionResult runStudySession(const std::vector<StudyTrial>& trials, PoseSource& poses,
                              const std::function<int(const StudyTrial&)>& rate,
                              const std::function<void(const StimulusRecord&, int)>& onFrame = {},
                              const std::function<void(double)>& waitUntil = {});

}  // namespace sosvr
