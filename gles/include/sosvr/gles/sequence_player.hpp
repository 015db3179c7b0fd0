#pragma once
// Plays a sequence through the renderer: per display frame, the content clock says which content frame is due, the
// decode thread's newest ready frame up to it is uploaded (the previous one held when it is late, late ones skipped),
// and the caller draws the eyes of that display time. Deterministic by default (display time is the caller's, and
// each due frame is waited for: what tests and offline renders need); with `realtime` nothing waits, so a decoder or
// renderer slower than the content shows as held and dropped frames.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "sosvr/core/playback/content_clock.hpp"
#include "sosvr/core/playback/sequence_decoder.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/sequence_upload.hpp"
#include "sosvr/gles/sos_renderer.hpp"

namespace sosvr::gles {

struct PlaybackOptions {
  bool realtime = false;
  bool loop = true;
  double startSeconds = 0.0;  ///< content time at display time 0
  int queue = 3;              ///< decoded frames ahead at most
  int decodeThreads = 0;      ///< video streams decoded at a time (0: one per core)
};

/// What one display frame showed.
struct PlaybackFrame {
  PacedFrame paced;            ///< counted frame shown, held, dropped since the last
  std::int64_t index = 0;      ///< the shown frame's index in the sequence
  bool uploaded = false;       ///< a new content frame was uploaded for it
};

/// Timings over a playback, one count per content frame (decode, upload) or display frame (render), in fixed memory.
struct PlaybackTimes {
  DurationHistogram decodeMs, uploadMs, renderMs;
};

class SequencePlayer {
 public:
  /// Opens the sequence (a source of either kind, openSequenceSource), allocates its double-buffered textures and the
  /// renderer for `expected`, starts decoding and waits for the first frame due. Throws sosvr::Error / GlError.
  SequencePlayer(const std::filesystem::path& sequence, const RenderSettings& expected, const PlaybackOptions& options);
  /// As above, from a source already opened (a caller that checks the sequence before it has a GL context).
  SequencePlayer(std::unique_ptr<SosFrameSource> source, const RenderSettings& expected, const PlaybackOptions& options);
  ~SequencePlayer();

  const SosManifest& manifest() const { return decoder_->source().manifest(); }
  const GpuSosDataset& dataset() const { return *dataset_; }
  SosRenderer& renderer() { return *renderer_; }
  const ContentClock& clock() const { return clock_; }

  /// One display frame at `displayNs` (nanoseconds from 0, non-decreasing; integers, so that a display frame exactly
  /// on a content frame's start shows that frame): uploads what is due, then `draw` renders (its time is render_ms).
  /// Throws the decoder's error once the frames before it have been shown.
  PlaybackFrame step(std::int64_t displayNs, const std::function<void(SosRenderer&)>& draw);
  /// Not looping: the content is over at this display time.
  bool ended(std::int64_t displayNs) const;

  const PacingCounts& counts() const { return pacer_.counts(); }
  PlaybackTimes times() const;
  /// The last step's display time and the content frame due then (−1 before the first step): what the counts add up
  /// to, shown or dropped, is every frame due by then.
  std::int64_t lastDisplayNs() const { return lastDisplayNs_; }
  std::int64_t lastDueFrame() const { return lastDue_; }

 private:
  void uploadFrame(DecodedSosFrame&& frame);
  void takeAndUpload(std::int64_t due);
  PlaybackOptions options_;
  std::unique_ptr<SequenceDecoder> decoder_;
  ContentClock clock_;
  FramePacer pacer_;
  std::unique_ptr<GpuSosDataset> dataset_;
  std::unique_ptr<SequenceUpload> upload_;
  std::unique_ptr<SosRenderer> renderer_;
  std::int64_t newestUploaded_ = -1;
  std::int64_t lastDisplayNs_ = -1, lastDue_ = -1;
  DurationHistogram uploadMs_, renderMs_;
};

}  // namespace sosvr::gles
