#pragma once
// An image-pattern sequence (or any sequence sosvr reads) into a video sequence: eight Matroska streams, colour
// through libx264/libx265/libaom-av1 at a CRF, depth as its inverse_u16 codes through FFV1 (lossless) or HEVC at
// 10 or 12 bits (lossy, as MPEG immersive video carries depth), with a sos.json naming them. Written into a staging
// folder and committed whole: an error leaves nothing behind.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sosvr/core/video/video_writer.hpp"

namespace sosvr {

struct SequenceEncodeOptions {
  VideoCodec colorCodec = VideoCodec::H264;
  int colorCrf = 18;
  int depthBits = 16;            ///< 16: lossless FFV1; 12 or 10: lossy HEVC
  int depthCrf = 0;              ///< lossy depth's CRF
  int keyFrameInterval = 30;
  std::optional<double> near;    ///< a `distance` source's inverse_u16 near plane (default: its first frame's nearest × 0.9)
  std::function<void(double)> progress;
};

struct EncodedStream {
  std::string file;     ///< in the output folder
  std::string encoder;  ///< libavcodec's name
  std::uint64_t bytes = 0;
  double megabitsPerSecond = 0.0;
};

struct SequenceEncodeReport {
  std::int64_t frames = 0;
  double seconds = 0.0;  ///< content duration
  std::vector<EncodedStream> streams;  ///< kPanoramas order, colour then depth
};

/// Parses --depth's "lossless" (16-bit FFV1) or "lossy:BITS" (BITS 10 or 12) into bits; throws sosvr::Error otherwise.
int parseDepthStorage(const std::string& text);

/// Encodes every frame of the sequence at `source` into `out`. Throws sosvr::Error (one line, naming the file and
/// frame) for a source that is not a sequence, a damaged frame, or an encoder that refuses.
SequenceEncodeReport encodeSequence(const std::filesystem::path& source, const std::filesystem::path& out,
                                    const SequenceEncodeOptions& options);

}  // namespace sosvr
