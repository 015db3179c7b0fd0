#pragma once
// Encodes VideoFrames into one Matroska file through libavcodec's encoders as Debian ships them: libx264 (H.264),
// libx265 (HEVC, colour and 10/12-bit depth), libaom-av1 (AV1) and FFV1 (lossless 16-bit depth). The caller writes
// into a staging folder; nothing here renames or deletes.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "sosvr/core/playback/frame_rate.hpp"
#include "sosvr/core/video/video_frame.hpp"

namespace sosvr {

enum class VideoCodec { H264, Hevc, Av1, Ffv1 };

/// "h264", "hevc", "av1", "ffv1"; throws sosvr::Error naming the text otherwise.
VideoCodec parseVideoCodec(const std::string& name);
std::string videoCodecName(VideoCodec codec);
/// The libavcodec encoder behind a codec ("libx264", "libx265", "libaom-av1", "ffv1").
std::string videoEncoderName(VideoCodec codec);

struct VideoEncoding {
  VideoCodec codec = VideoCodec::H264;
  int crf = 23;                              ///< constant rate factor (x264/x265 0–51, AV1 0–63; FFV1 ignores it)
  VideoPixels pixels = VideoPixels::Yuv420p8;
  int bits = 8;                              ///< 8 for colour; 16 (FFV1), 12 or 10 (HEVC) for depth
  YuvColour colour;                          ///< tagged in the stream (colour)
  int keyFrameInterval = 30;                 ///< frames between key frames (seeking decodes from the one before)
};

/// Colour at a CRF (BT.709 limited range, centre chroma: what rgb8ToYuv420 writes).
VideoEncoding colourEncoding(VideoCodec codec, int crf, int keyFrameInterval = 30);
/// Depth: 16 bits is lossless FFV1, 10 or 12 bits HEVC at a CRF.
VideoEncoding depthEncoding(int bits, int crf = 0, int keyFrameInterval = 30);

/// Throws sosvr::Error when the combination cannot be encoded (a CRF out of range, FFV1 for colour, 10-bit H.264 depth).
void validateVideoEncoding(const VideoEncoding& encoding);

class VideoWriter {
 public:
  /// Creates `path`; throws sosvr::Error ("<path>: …") when the encoder is missing from this FFmpeg or refuses.
  VideoWriter(const std::filesystem::path& path, int width, int height, FrameRate rate, const VideoEncoding& encoding);
  ~VideoWriter();
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;

  /// Encodes the next frame (its size and pixels as opened). Depth codes are scaled to the stream's bits.
  void write(const VideoFrame& frame);
  /// Flushes the encoder and closes the file; returns its size in bytes.
  std::uint64_t finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sosvr
