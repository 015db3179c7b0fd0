#pragma once
// Reads one video stream (the first video stream of a container FFmpeg's libavformat opens) frame by frame through
// libavcodec, as VideoFrames: colour as 8-bit 4:2:0 Y'CbCr planes, depth as 16-bit codes. Frames must sit on a
// constant frame-rate grid; anything else, and every decoder error, is one sosvr::Error line naming file and frame.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "sosvr/core/playback/frame_rate.hpp"
#include "sosvr/core/video/video_frame.hpp"

namespace sosvr {

struct VideoStreamInfo {
  int width = 0, height = 0;
  VideoPixels pixels = VideoPixels::Yuv420p8;
  int bits = 8;                ///< bits per sample as stored: 8 (colour), 10, 12 or 16 (depth)
  YuvColour colour;            ///< the stream's tags (colour only; untagged: BT.601 below 720 rows, else BT.709)
  FrameRate rate;              ///< the container's frame rate
  std::int64_t frames = -1;    ///< frame count the container states (or its duration implies); -1 when it says nothing
  std::string codec;           ///< the decoder's name ("h264", "hevc", "libdav1d", "ffv1")
  std::string pixelFormat;     ///< FFmpeg's name ("yuv420p", "gray16le")
};

class VideoReader {
 public:
  /// Opens `path` and its decoder; `threads` decoder threads (0: FFmpeg picks). Throws sosvr::Error ("<path>: …") for
  /// a missing or unreadable file, no video stream, a codec or pixel format sosvr does not read.
  explicit VideoReader(const std::filesystem::path& path, int threads = 1);
  ~VideoReader();
  VideoReader(VideoReader&&) noexcept;
  VideoReader& operator=(VideoReader&&) noexcept;

  const VideoStreamInfo& info() const;
  const std::filesystem::path& path() const;
  /// Decodes the next frame into `frame` (reusing its buffers): true, or false at the end of the stream. Throws
  /// sosvr::Error ("<path>: frame K: …") for damaged data or a frame off the constant frame-rate grid.
  bool read(VideoFrame& frame);
  /// The next read returns frame `index` (decoding from the key frame before it).
  void seek(std::int64_t index);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Throws sosvr::Error ("<path>: …") unless the stream carries `pixels` (colour or depth) and, where its container
/// states a count, `frames` frames: what every stream of a sequence must.
void requireSequenceStream(const VideoReader& reader, VideoPixels pixels, std::int64_t frames);

}  // namespace sosvr
