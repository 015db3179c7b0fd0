#include "sosvr/hmd/fusion/pose_sources.hpp"

#include <algorithm>
#include <cmath>

namespace sosvr::hmd {

namespace {
int64_t toNs(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e9)); }

// Samples wait for the next estimate; with nobody asking (a recording), at most this many (10 s at 1 kHz) wait,
// and older ones go into the filter at once, so memory stays bounded however long the session.
constexpr size_t kMaxPending = 10'000;

// Lets a feeder (a replay) deliver samples until one lies beyond the asked time, or it has no more.
template <class Sample>
void readAhead(const std::function<bool(int64_t)>& feeder, std::mutex& mutex, const std::deque<Sample>& pending, int64_t atNs) {
  if (!feeder) return;
  while (true) {
    {
      std::lock_guard lock(mutex);
      if (!pending.empty() && pending.back().timestamp_ns > atNs) return;
    }
    if (!feeder(atNs)) return;
  }
}
}  // namespace

ImuPoseSource::ImuPoseSource(int64_t originNs, ImuFusionSettings fusion, PredictionSettings prediction, std::optional<NeckModel> neck)
    : originNs_(originNs), prediction_(prediction), neck_(neck), fusion_(fusion) {}

void ImuPoseSource::onImuSample(const ImuSample& sample) {
  std::lock_guard lock(mutex_);
  pending_.push_back(sample);
  while (pending_.size() > kMaxPending) {
    fusion_.update(pending_.front());
    pending_.pop_front();
  }
}

ImuFusion ImuPoseSource::fusion() const {
  std::lock_guard lock(mutex_);
  return fusion_;
}

PoseEstimate ImuPoseSource::estimate(double seconds) {
  const int64_t atNs = originNs_ + toNs(seconds);
  readAhead(feeder_, mutex_, pending_, atNs);
  std::lock_guard lock(mutex_);
  while (!pending_.empty() && pending_.front().timestamp_ns <= atNs) {
    const ImuSample& s = pending_.front();
    // Samples resume after a gap (an unplug): keep the pose that was shown meanwhile, held at the horizon.
    if (fusion_.initialized() && (s.timestamp_ns - fusion_.lastTimestampNs()) * 1e-9 > fusion_.settings().max_gap_seconds)
      fusion_.coast(std::min((s.timestamp_ns - fusion_.lastTimestampNs()) * 1e-9, prediction_.max_prediction_s));
    fusion_.update(s);
    pending_.pop_front();
  }
  PoseEstimate result;
  if (!fusion_.initialized()) {
    result.stale = true;
    return result;
  }
  const double since = (atNs - fusion_.lastTimestampNs()) * 1e-9;
  result.stale = since > prediction_.stale_after_s;
  // Predict to the asked time, but not further than the horizon: beyond it the last rate is a guess, and an
  // unplugged device must not leave the view spinning.
  const double ahead = std::clamp(since, 0.0, prediction_.max_prediction_s);
  const glm::dquat q = predictOrientation(fusion_.orientation(), fusion_.angularVelocity(), ahead);
  result.pose.orientation = q;
  if (neck_) result.pose.position = neck_->eyeOffset(q);
  return result;
}

TrackerPoseSource::TrackerPoseSource(int64_t originNs, PredictionSettings prediction) : originNs_(originNs), prediction_(prediction) {}

void TrackerPoseSource::onTrackerSample(const TrackerSample& sample) {
  std::lock_guard lock(mutex_);
  pending_.push_back(sample);
  if (pending_.size() > kMaxPending) pending_.pop_front();  // only the last two matter once they are consumed
}

PoseEstimate TrackerPoseSource::estimate(double seconds) {
  const int64_t atNs = originNs_ + toNs(seconds);
  readAhead(feeder_, mutex_, pending_, atNs);
  std::lock_guard lock(mutex_);
  while (!pending_.empty() && pending_.front().timestamp_ns <= atNs) {
    TrackerSample s = pending_.front();
    pending_.pop_front();
    if (last_) {  // an invalid part keeps its last valid value
      if (!s.position_valid) s.pose.position = last_->pose.position;
      if (!s.orientation_valid) s.pose.orientation = last_->pose.orientation;
    }
    if (last_ && s.timestamp_ns <= last_->timestamp_ns) continue;
    previous_ = last_;
    last_ = s;
  }
  PoseEstimate result;
  if (!last_) {
    result.stale = true;
    return result;
  }
  const double since = (atNs - last_->timestamp_ns) * 1e-9;
  result.stale = since > prediction_.stale_after_s;
  result.pose = last_->pose;
  if (previous_) {
    const double span = (last_->timestamp_ns - previous_->timestamp_ns) * 1e-9;
    const double ahead = std::clamp(since, 0.0, prediction_.max_prediction_s);
    if (span > 0.0 && span < prediction_.stale_after_s) {
      const double w = ahead / span;  // constant-velocity extrapolation in position and orientation
      result.pose.position += (last_->pose.position - previous_->pose.position) * w;
      glm::dquat delta = last_->pose.orientation * glm::conjugate(previous_->pose.orientation);
      if (delta.w < 0.0) delta = -delta;
      const double angle = 2.0 * std::acos(std::clamp(delta.w, -1.0, 1.0));
      const glm::dvec3 v(delta.x, delta.y, delta.z);
      if (glm::length(v) > 1e-12)
        result.pose.orientation = glm::normalize(glm::angleAxis(angle * w, glm::normalize(v)) * last_->pose.orientation);
    }
  }
  return result;
}

}  // namespace sosvr::hmd
