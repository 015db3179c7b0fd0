#include "sosvr/core/study/study_session.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/error.hpp"

namespace sosvr {

TrajectoryPoseSource::TrajectoryPoseSource(std::vector<TrajectorySample> samples) : samples_(std::move(samples)) {
  if (samples_.size() < 2) throw Error("a pose source needs at least two trajectory samples");
  for (size_t i = 1; i < samples_.size(); ++i)
    if (!(samples_[i].t > samples_[i - 1].t)) throw Error("pose source: trajectory times must increase");
}

Pose TrajectoryPoseSource::poseAt(double seconds) const {
  const double start = samples_.front().t, span = samples_.back().t - start;
  double t = std::fmod(seconds, span);
  if (t < 0.0) t += span;
  t += start;
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t, [](double v, const TrajectorySample& s) { return v < s.t; });
  const size_t hi = std::clamp<size_t>(static_cast<size_t>(it - samples_.begin()), 1, samples_.size() - 1);
  const TrajectorySample &a = samples_[hi - 1], &b = samples_[hi];
  const double w = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  return Pose{glm::mix(a.pose.position, b.pose.position, w), glm::slerp(a.pose.orientation, b.pose.orientation, w)};
}

SessionResult runStudySession(const std::vector<StudyTrial>& trials, PoseSource& poses, const StudySessionHooks& hooks) {
  SessionResult result;
  runStudySession(trials, poses, hooks, result);
  return result;
}

SessionResult completedTrials(const SessionResult& result) {
  SessionResult out;
  out.ratings = result.ratings;
  for (const StimulusRecord& s : result.stimuli)
    if (std::any_of(result.ratings.begin(), result.ratings.end(), [&](const StudyRating& r) { return r.trial.trial == s.trial.trial; }))
      out.stimuli.push_back(s);
  return out;
}

void runStudySession(const std::vector<StudyTrial>& trials, PoseSource& poses, const StudySessionHooks& hooks, SessionResult& result) {
  if (!hooks.rate) throw Error("a study session needs a rater");
  result = {};
  double clock = 0.0;
  for (const StudyTrial& trial : trials) {
    const int frames = std::max(1, static_cast<int>(std::lround(trial.timing.stimulusSeconds * kTrajectoryRate)));
    for (int part = 0; part < 2; ++part) {
      StimulusRecord record{trial, part == 0, part == 0 ? trial.firstMode : trial.secondMode, {}};
      if (hooks.waitUntil) hooks.waitUntil(clock);
      const glm::dvec3 origin = poses.estimate(clock).pose.position;  // reset: the viewer starts each stimulus at the origin
      for (int f = 0; f < frames; ++f) {
        if (hooks.waitUntil) hooks.waitUntil(clock + f / kTrajectoryRate);
        const Pose head = poses.estimate(clock + f / kTrajectoryRate).pose;
        record.trajectory.push_back({"", f / kTrajectoryRate, Pose{head.position - origin, head.orientation}});
        if (hooks.onFrame) hooks.onFrame(record, f);
      }
      clock += trial.timing.stimulusSeconds + (part == 0 ? trial.timing.restSeconds : 0.0);
      result.stimuli.push_back(std::move(record));
    }
    int rating = 99;
    for (int attempt = 0; attempt < 3 && (rating < -3 || rating > 3); ++attempt) rating = hooks.rate(trial);
    if (rating < -3 || rating > 3) throw Error("trial " + std::to_string(trial.trial) + ": no valid rating (-3 ... +3) given");
    result.ratings.push_back({trial, rating});
    if (hooks.now) clock = std::max(clock, hooks.now());
  }
}

}  // namespace sosvr
