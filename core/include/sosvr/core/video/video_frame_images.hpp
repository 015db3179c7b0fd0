#pragma once
// A decoded video frame as the images a dataset holds: colour through the stream's Y'CbCr matrix and sRGB to linear
// light, depth codes through the dataset's inverse_u16 encoding. Reading one frame of a stream as a still.
#include <cstdint>
#include <filesystem>

#include "sosvr/core/data/depth_encoding.hpp"
#include "sosvr/core/data/image.hpp"
#include "sosvr/core/video/video_frame.hpp"

namespace sosvr {

ColorImage colorImageOf(const VideoFrame& frame);
DepthImage depthImageOf(const VideoFrame& frame, const DepthEncoding& encoding);

/// Frame `index` of the video stream at `path`, which must hold `frames` frames of `pixels` (where the container
/// states a count). Throws sosvr::Error ("<path>: …") naming the mismatch or the damaged frame.
VideoFrame readVideoFrame(const std::filesystem::path& path, std::int64_t index, std::int64_t frames, VideoPixels pixels);

}  // namespace sosvr
