#include "sosvr/core/playback/content_clock.hpp"

#include <algorithm>
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr {

ContentClock::ContentClock(const Options& options) : options_(options) {
  if (options.frames < 1) throw Error("a sequence needs at least one frame, not " + std::to_string(options.frames));
  if (options.startNs < 0) throw Error("a sequence's start offset cannot be negative");
  if (options.rate.numerator < 1 || options.rate.denominator < 1)
    throw Error("frame rate " + frameRateText(options.rate) + " is not positive");
}

std::int64_t ContentClock::contentNs(std::int64_t displayNs) const {
  return options_.startNs + (paused_ ? pausedAtNs_ : displayNs) - pausedTotalNs_;
}

std::int64_t ContentClock::unclampedFrame(std::int64_t contentNs) const {
  // floor(t · numerator / (denominator · 1e9)), exact at every frame boundary: whole seconds and the rest apart, so
  // that no product passes 2e15 (terms up to kMaxFrameRateTerm, content time up to 292 years).
  constexpr std::int64_t kSecondNs = 1'000'000'000;
  const std::int64_t t = std::max<std::int64_t>(contentNs, 0), num = options_.rate.numerator, den = options_.rate.denominator;
  const std::int64_t wholes = t / kSecondNs * num, rest = t % kSecondNs;
  return wholes / den + (wholes % den * kSecondNs + rest * num) / (den * kSecondNs);
}

std::int64_t ContentClock::dueFrame(std::int64_t displayNs) const {
  const std::int64_t frame = unclampedFrame(contentNs(displayNs));
  return options_.loop ? frame : std::min(frame, options_.frames - 1);
}

bool ContentClock::ended(std::int64_t displayNs) const { return !options_.loop && unclampedFrame(contentNs(displayNs)) >= options_.frames; }

void ContentClock::pause(std::int64_t displayNs) {
  if (paused_) return;
  paused_ = true;
  pausedAtNs_ = displayNs;
}

void ContentClock::resume(std::int64_t displayNs) {
  if (!paused_) return;
  pausedTotalNs_ += displayNs - pausedAtNs_;
  paused_ = false;
}

PacedFrame FramePacer::next(std::int64_t due, std::int64_t newestReady) {
  ++counts_.displayFrames;
  if (expected_ < 0) expected_ = due;  // playback starts here: earlier frames are not owed
  PacedFrame out;
  const std::int64_t candidate = std::min(due, newestReady);
  if (candidate >= expected_) {  // a frame not shown before
    out.dropped = candidate - expected_;
    counts_.dropped += out.dropped;
    ++counts_.contentFramesShown;
    last_ = candidate;
    expected_ = candidate + 1;
  }
  out.frame = last_;
  out.held = last_ < due;
  counts_.held += out.held;
  return out;
}

}  // namespace sosvr
