#include "sosvr/core/video/sequence_encoder.hpp"

#include <fstream>

#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {

namespace fs = std::filesystem;

int parseDepthStorage(const std::string& text) {
  if (text == "lossless") return 16;
  if (text == "lossy:10") return 10;
  if (text == "lossy:12") return 12;
  throw Error("depth storage \"" + text + "\" is not lossless, lossy:10 or lossy:12");
}

namespace {

VideoFrame colourFrameOf(const ColorImage& image, const YuvColour& colour) {
  std::vector<std::uint8_t> codes(image.rgb.size());
  for (size_t i = 0; i < codes.size(); ++i) codes[i] = linearToSrgb8(image.rgb[i]);
  VideoFrame f;
  f.width = image.width;
  f.height = image.height;
  f.colour = colour;
  rgb8ToYuv420(codes, image.width, image.height, colour, f.planes);
  return f;
}

VideoFrame depthFrameOf(const DepthImage& depth, const DepthEncoding& encoding) {
  VideoFrame f;
  f.width = depth.width;
  f.height = depth.height;
  f.pixels = VideoPixels::Gray16;
  f.gray.resize(depth.values.size());
  for (size_t i = 0; i < f.gray.size(); ++i) f.gray[i] = encodeInverseU16(depth.values[i], encoding);
  return f;
}

}  // namespace

SequenceEncodeReport encodeSequence(const fs::path& source, const fs::path& out, const SequenceEncodeOptions& options) {
  VideoEncoding colour = colourEncoding(options.colorCodec, options.colorCrf, options.keyFrameInterval);
  VideoEncoding depth = depthEncoding(options.depthBits, options.depthCrf, options.keyFrameInterval);
  try {
    validateVideoEncoding(colour);
    validateVideoEncoding(depth);
  } catch (const Error& e) {
    throw Error("encode: " + std::string(e.what()));
  }
  SosDataset frame = readSosDataset(source, nullptr, 0);
  if (!frame.manifest.sequence) throw Error(source.string() + ": not a sequence (sos.json has no \"sequence\"): nothing to encode");
  const SequenceInfo sequence = *frame.manifest.sequence;
  SosManifest manifest = frame.manifest;
  manifest.depthEncoding = sequenceDepthEncoding(frame, options.near);

  StagingDirectory staging(out);
  SequenceEncodeReport report;
  report.frames = sequence.frames;
  report.seconds = static_cast<double>(sequence.frames) / sequence.rate.perSecond();
  std::vector<VideoWriter> writers;
  for (size_t i = 0; i < 4; ++i) {
    const std::string base(panoramaName(kPanoramas[i]));
    manifest.panoramas[i] = {base + ".mkv", base + "_depth.mkv"};
    const auto& p = frame.panoramas[i];
    writers.emplace_back(staging.path() / manifest.panoramas[i].color, p.color.width, p.color.height, sequence.rate, colour);
    writers.emplace_back(staging.path() / manifest.panoramas[i].depth, p.depth.width, p.depth.height, sequence.rate, depth);
    report.streams.push_back({manifest.panoramas[i].color, videoEncoderName(colour.codec)});
    report.streams.push_back({manifest.panoramas[i].depth, videoEncoderName(depth.codec)});
  }
  const DatasetSizes sizes = frame.sizes();
  for (std::int64_t k = 0; k < sequence.frames; ++k) {
    if (k > 0) frame = readSosDataset(source, nullptr, k);
    requireSequenceSizes(frame, sizes, source);  // a stream keeps one size
    for (size_t i = 0; i < 4; ++i) {
      const auto& p = frame.panoramas[i];
      writers[2 * i].write(colourFrameOf(p.color, colour.colour));
      writers[2 * i + 1].write(depthFrameOf(p.depth, manifest.depthEncoding));
    }
    if (options.progress) options.progress(static_cast<double>(k + 1) / static_cast<double>(sequence.frames));
  }
  for (size_t s = 0; s < writers.size(); ++s) {
    report.streams[s].bytes = writers[s].finish();
    report.streams[s].megabitsPerSecond = static_cast<double>(report.streams[s].bytes) * 8.0 / report.seconds / 1e6;
  }
  std::error_code ec;
  if (fs::is_directory(source / "ground_truth", ec)) fs::copy(source / "ground_truth", staging.path() / "ground_truth", fs::copy_options::recursive);
  {
    std::ofstream json(staging.path() / "sos.json", std::ios::binary);
    json << serializeSosManifest(manifest);
    if (!json) throw Error((staging.path() / "sos.json").string() + ": write failed");
  }
  staging.commit();
  return report;
}

}  // namespace sosvr
