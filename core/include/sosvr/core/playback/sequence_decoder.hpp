#pragma once
// Decoding a sequence off the render thread: a source decodes one frame at a time (eight video streams, or a frame's
// image files) into what the GPU takes as it is (colour as Y'CbCr planes or sRGB codes, depth as inverse_u16 codes,
// the splat's tile bounds); a decode thread runs it ahead of the display into a bounded queue of recycled buffers,
// jumps past frames already too late to be shown, and hands errors over after the frames decoded before them.
#include <array>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "sosvr/core/data/depth_encoding.hpp"
#include "sosvr/core/data/sos_manifest.hpp"
#include "sosvr/core/metrics/duration_histogram.hpp"
#include "sosvr/core/render/splat_tiles.hpp"
#include "sosvr/core/video/video_frame.hpp"

namespace sosvr {

struct DecodedPanorama {
  VideoFrame color;                   ///< Yuv420p8 (video) or Rgba8 (image files)
  int depthWidth = 0, depthHeight = 0;
  std::vector<std::uint16_t> depth;   ///< inverse_u16 codes of the source's depthEncoding()
  TileGrids tiles;                    ///< of the depth those codes decode to
};

struct DecodedSosFrame {
  std::int64_t frame = -1;            ///< counted across loops, as ContentClock counts
  std::array<DecodedPanorama, 4> panoramas;
  double decodeMs = 0.0;              ///< wall time of decoding it (and building its tiles)
};

class SosFrameSource {
 public:
  virtual ~SosFrameSource() = default;
  virtual const SosManifest& manifest() const = 0;
  /// The encoding of the depth codes it hands over (the GPU's inverse depth).
  virtual const DepthEncoding& depthEncoding() const = 0;
  /// Decodes sequence frame `index` (0 … frames − 1) into `out` (reusing its buffers); any index, in any order (a
  /// video stream seeks when it is not the next one). Throws sosvr::Error naming the file and the frame.
  virtual void decode(std::int64_t index, DecodedSosFrame& out) = 0;
};

/// The source for a sequence folder: its video streams (FFmpeg) or its image patterns (OpenImageIO). Opening reads
/// frame 0's sizes; every later frame must have them. `decodeThreads` video streams decode at a time (0: one per
/// core, up to the eight streams). Throws sosvr::Error for a still dataset, or threads outside 0 to 64.
std::unique_ptr<SosFrameSource> openSequenceSource(const std::filesystem::path& folder, int decodeThreads = 0);

class SequenceDecoder {
 public:
  struct Options {
    int capacity = 3;   ///< decoded frames queued ahead at most
    bool loop = true;   ///< after the last frame, the first again (counted on)
  };
  SequenceDecoder(std::unique_ptr<SosFrameSource> source, const Options& options);
  ~SequenceDecoder();
  SequenceDecoder(const SequenceDecoder&) = delete;
  SequenceDecoder& operator=(const SequenceDecoder&) = delete;

  const SosFrameSource& source() const { return *source_; }
  /// Removes every queued frame counted ≤ `due` and returns the newest of them (none: nullopt). A decoding error is
  /// thrown once the frame it struck is due and the frames decoded before it are handed out.
  std::optional<DecodedSosFrame> takeUpTo(std::int64_t due);
  /// Gives a frame's buffers back for reuse (so memory stays flat).
  void recycle(DecodedSosFrame&& frame);
  /// Frames counted before `frame` are not decoded from now on: a decoder behind it goes straight to it.
  void skipBefore(std::int64_t frame);
  /// Blocks until frame `frame` (counted) is queued or passed, the source ended or failed.
  void waitFor(std::int64_t frame);
  /// Not looping, every frame has been decoded and taken.
  bool finished();
  /// Decode times of the frames kept (fixed memory however long it plays).
  DurationHistogram decodeTimes();

 private:
  void run();
  std::unique_ptr<SosFrameSource> source_;
  Options options_;
  std::int64_t frames_ = 1;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<DecodedSosFrame> queue_;
  std::vector<DecodedSosFrame> spare_;
  DurationHistogram decodeTimes_;
  std::int64_t next_ = 0;        // the counted frame the thread decodes next
  std::int64_t skipBefore_ = 0;
  bool stop_ = false, ended_ = false;
  std::exception_ptr failure_;
  std::int64_t failedAt_ = 0;    // the counted frame whose decoding failed
  std::thread thread_;
};

}  // namespace sosvr
