// readSosTexels apart from toSosTexels: a program that uploads datasets made in memory (sosvr-bench-gl) links no
// image or video library.
#include "data/dataset_files.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_texels.hpp"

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

SosTexels readSosTexels(const fs::path& folder, SosReadTimes* times, std::int64_t frame) {
  return readDatasetFrameAs<SosTexels>(folder, times, frame, EightBitSamples::AsCodes,
                                       [](const DatasetFrameFiles& files, size_t slot, DecodedImage&& decoded) {
                                         return files.video[slot] ? encodeSrgb8(slotVideoColor(files, slot))
                                                                  : srgbImageOf(std::move(decoded), files.paths[slot].string());
                                       });
}

}  // namespace sosvr
