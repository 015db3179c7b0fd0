#pragma once
// Which content frame a display frame shows. The display runs at its own rate (90 Hz on a headset) and the content
// at the sequence's; the clock maps display time to content time (from a start offset, frozen while paused) and so
// to the frame due, counted across loops. The pacer then decides what is shown given how far decoding has got: the
// due frame when it is ready, else the newest ready one (the previous frame held), and counts frames passed over.
#include <cstdint>

#include "sosvr/core/playback/frame_rate.hpp"

namespace sosvr {

class ContentClock {
 public:
  struct Options {
    FrameRate rate;
    std::int64_t frames = 1;   ///< in the sequence, at least 1
    bool loop = true;          ///< after the last frame, the first again; else the last is held
    std::int64_t startNs = 0;  ///< content time at display time 0, at least 0
  };
  /// Throws sosvr::Error for fewer than one frame or a negative start.
  explicit ContentClock(const Options& options);

  /// Content time at display time `displayNs` (nanoseconds of the display's clock since playback began;
  /// non-decreasing across calls, as are the pause and resume times).
  std::int64_t contentNs(std::int64_t displayNs) const;
  /// The frame due at `displayNs`, counted from the sequence's first across loops (the second loop's first frame is
  /// `frames`): frame k is due from k · denominator / numerator seconds of content time, exactly. Not looping,
  /// it stays at frames − 1.
  std::int64_t dueFrame(std::int64_t displayNs) const;
  /// A counted frame's index in the sequence.
  std::int64_t indexOf(std::int64_t frame) const { return frame % options_.frames; }
  /// Not looping: whether content time has passed the last frame's end.
  bool ended(std::int64_t displayNs) const;

  /// Content time stops at `displayNs` until resume; pausing twice, or resuming while running, changes nothing.
  void pause(std::int64_t displayNs);
  void resume(std::int64_t displayNs);
  bool paused() const { return paused_; }

  const Options& options() const { return options_; }

 private:
  std::int64_t unclampedFrame(std::int64_t contentNs) const;
  Options options_;
  bool paused_ = false;
  std::int64_t pausedAtNs_ = 0;     // display time of the current pause
  std::int64_t pausedTotalNs_ = 0;  // display time spent paused before it
};

/// What one display frame shows.
struct PacedFrame {
  std::int64_t frame = -1;   ///< counted as ContentClock::dueFrame counts; −1 while nothing is ready yet
  bool held = false;         ///< the due frame was not ready: an earlier one is shown (again)
  std::int64_t dropped = 0;  ///< frames passed over since the previous display frame, never shown
};

/// Counts over a playback: `display_frames`, `content_frames_shown`, `held`, `dropped` of `sosvr play --json`.
struct PacingCounts {
  std::int64_t displayFrames = 0;
  std::int64_t contentFramesShown = 0;  ///< distinct content frames shown
  std::int64_t held = 0;
  std::int64_t dropped = 0;
};

class FramePacer {
 public:
  /// The display frame whose due frame is `due`, with frames up to `newestReady` decoded (in order, −1 for none):
  /// the due frame if it is ready, else the newest ready one. Frames never go backwards; those between the last
  /// shown and the one shown now are dropped (the first display frame starts the count at its due frame, so a
  /// start offset drops nothing).
  PacedFrame next(std::int64_t due, std::int64_t newestReady);
  const PacingCounts& counts() const { return counts_; }

 private:
  PacingCounts counts_;
  std::int64_t last_ = -1;      // the frame last shown
  std::int64_t expected_ = -1;  // the first frame that should be shown next (the first due, at the start)
};

}  // namespace sosvr
