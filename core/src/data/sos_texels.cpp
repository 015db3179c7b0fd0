#include "sosvr/core/data/sos_texels.hpp"

#include <chrono>

#include "data/dataset_files.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/render/parallel_rows.hpp"
#include "sosvr/core/video/video_frame_images.hpp"

namespace sosvr {

namespace fs = std::filesystem;

namespace {

// A decoded colour file as sRGB codes: an 8-bit file's own (its alpha dropped), anything else through linear light.
SrgbImage srgbImageOf(DecodedImage&& image, const std::string& name) {
  if (image.codes.empty()) return encodeSrgb8(toColorImage(image, name));
  requireColorChannels(image, name);
  SrgbImage out;
  out.width = image.width;
  out.height = image.height;
  if (image.channels == 3) {
    out.codes = std::move(image.codes);
    return out;
  }
  out.codes.resize(static_cast<size_t>(image.width) * image.height * 3);
  for (size_t i = 0, n = out.codes.size() / 3; i < n; ++i)
    for (size_t c = 0; c < 3; ++c) out.codes[i * 3 + c] = image.codes[i * 4 + c];
  return out;
}

}  // namespace

SosTexels toSosTexels(const SosDataset& dataset) {
  SosTexels out;
  out.manifest = dataset.manifest;
  out.frame = dataset.frame;
  parallelRows(4, 0, [&](int k) {
    const PanoramaImages& p = dataset.panoramas[static_cast<size_t>(k)];
    out.panoramas[static_cast<size_t>(k)] = {encodeSrgb8(p.color), p.depth};
  });
  return out;
}

SosTexels readSosTexels(const fs::path& folder, SosReadTimes* times, std::int64_t frame) {
  const DatasetFrameFiles files = findDatasetFrameFiles(folder, frame);
  SosTexels texels;
  texels.manifest = files.manifest;
  texels.frame = frame;
  const auto start = std::chrono::steady_clock::now();
  std::array<DecodedImage, 8> decoded = decodeDatasetImages(files, EightBitSamples::AsCodes);
  const auto decodedAt = std::chrono::steady_clock::now();
  const std::int64_t frames = texels.manifest.sequence ? texels.manifest.sequence->frames : 1;
  forEachDatasetImage([&](size_t i) {
    PanoramaTexels& p = texels.panoramas[i / 2];
    const fs::path& path = files.paths[i];
    if (files.video[i] && i % 2 == 0) p.color = encodeSrgb8(colorImageOf(readVideoFrame(path, frame, frames, VideoPixels::Yuv420p8)));
    else if (files.video[i]) p.depth = depthImageOf(readVideoFrame(path, frame, frames, VideoPixels::Gray16), texels.manifest.depthEncoding);
    else if (i % 2 == 0) p.color = srgbImageOf(std::move(decoded[i]), path.string());
    else p.depth = decodeDepthImage(std::move(decoded[i]), texels.manifest.depthEncoding, path.string());
    decoded[i] = DecodedImage{};
  });
  std::array<PanoramaShape, 4> shapes;
  for (size_t k = 0; k < 4; ++k) {
    const PanoramaTexels& p = texels.panoramas[k];
    shapes[k] = {p.color.width, p.color.height, &p.depth};
  }
  validatePanoramas(texels.manifest, frame, shapes, folder.string());
  if (times) {
    times->decodeMs = std::chrono::duration<double, std::milli>(decodedAt - start).count();
    times->convertMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - decodedAt).count();
  }
  return texels;
}

}  // namespace sosvr
