#include "sosvr/core/video/video_frame_images.hpp"

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/core/video/video_reader.hpp"

namespace sosvr {

ColorImage colorImageOf(const VideoFrame& frame) {
  ColorImage image(frame.width, frame.height);
  const std::vector<float> encoded = yuv420ToRgb(frame.planes, frame.width, frame.height, frame.colour);
  for (size_t i = 0; i < encoded.size(); ++i) image.rgb[i] = srgbToLinear(encoded[i]);
  return image;
}

DepthImage depthImageOf(const VideoFrame& frame, const DepthEncoding& encoding) {
  DepthImage depth(frame.width, frame.height);
  for (size_t i = 0; i < frame.gray.size(); ++i) depth.values[i] = decodeInverseU16(frame.gray[i], encoding);
  return depth;
}

VideoFrame readVideoFrame(const std::filesystem::path& path, std::int64_t index, std::int64_t frames, VideoPixels pixels) {
  VideoReader reader(path);
  requireSequenceStream(reader, pixels, frames);
  if (index > 0) reader.seek(index);
  VideoFrame frame;
  if (!reader.read(frame)) throw Error(path.string() + ": frame " + std::to_string(index) + ": the stream ends before it");
  return frame;
}

}  // namespace sosvr
