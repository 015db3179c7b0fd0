#pragma once
// Playing a study plan for one subject (sosvr study run): per trial stimulus A for 10 s, 1.5 s rest, stimulus B for
// 10 s, then a rating. Each stimulus records the head trajectory at 90 Hz with the position reset to the origin at
// its start and the orientation kept, as in the paper.
#include <functional>
#include <vector>

#include "sosvr/core/data/trajectory.hpp"
#include "sosvr/core/study/pose_source.hpp"
#include "sosvr/core/study/study.hpp"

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
  std::vector<TrajectorySample> trajectory;  ///< 90 Hz (900 samples for 10 s), t from 0, position relative to the stimulus start
};

struct SessionResult {
  std::vector<StudyRating> ratings;
  std::vector<StimulusRecord> stimuli;
};

/// What a session shows and how its time passes. Only `rate` is required; without a clock the session runs on
/// stimulus time alone, as fast as it can (a dry run or a recorded pose source).
struct StudySessionHooks {
  /// The rating screen: −3 … +3; anything else is asked again, up to three times, then the session stops with
  /// sosvr::Error.
  std::function<int(const StudyTrial&)> rate{};
  /// Sees every recorded frame, after its pose is sampled (renderers hook in here).
  std::function<void(const StimulusRecord&, int frame)> onFrame{};
  /// Called before each frame is sampled and before each stimulus: a live pose source (a headset) needs the
  /// session to run in real time, and a display keeps presenting while it waits (the rest screen).
  std::function<void(double sessionSeconds)> waitUntil{};
  /// The session clock, read after each rating: the next trial starts when the subject has answered, however long
  /// that took. Without it the rating takes no time.
  std::function<double()> now{};
};

/// Runs `trials` (one subject's, in order), each with its own timing (a frame every 1/90 s of the stimulus).
SessionResult runStudySession(const std::vector<StudyTrial>& trials, PoseSource& poses, const StudySessionHooks& hooks);

/// The same, filling `result` as it goes: when a hook throws (the operator stops the session), `result` holds
/// every stimulus recorded and every rating given so far.
void runStudySession(const std::vector<StudyTrial>& trials, PoseSource& poses, const StudySessionHooks& hooks, SessionResult& result);

/// `result` without the stimuli of trials that have no rating yet (a session stopped mid-trial).
SessionResult completedTrials(const SessionResult& result);

}  // namespace sosvr
