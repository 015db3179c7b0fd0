#include "sosvr/core/data/sos_dataset.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <span>
#include <vector>

#include "data/dataset_files.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/data/frame_pattern.hpp"

namespace sosvr {

namespace fs = std::filesystem;

bool DatasetSizes::integerFactorApart() const {
  if (colorWidth <= 0 || colorHeight <= 0 || depthWidth <= 0 || depthHeight <= 0) return false;
  if (colorWidth >= depthWidth)
    return colorWidth % depthWidth == 0 && colorHeight % depthHeight == 0 && colorWidth / depthWidth == colorHeight / depthHeight;
  return depthWidth % colorWidth == 0 && depthHeight % colorHeight == 0 && depthWidth / colorWidth == depthHeight / colorHeight;
}

std::string DatasetSizes::text() const {
  return "colour " + sizeText(colorWidth, colorHeight) + ", depth " + sizeText(depthWidth, depthHeight);
}

void validateSosDataset(const SosDataset& dataset, const std::string& where) { validateFrame(dataset, where); }

SosDataset readSosDataset(const fs::path& folder, SosReadTimes* times, std::int64_t frame) {
  return readDatasetFrameAs<SosDataset>(folder, times, frame, EightBitSamples::AsFloats,
                                        [](const DatasetFrameFiles& files, size_t slot, DecodedImage&& decoded) {
                                          return files.video[slot] ? slotVideoColor(files, slot) : toColorImage(decoded, files.paths[slot].string());
                                        });
}

void requireSequenceSizes(const SosDataset& frame, const DatasetSizes& first, const fs::path& folder) {
  if (frame.sizes() == first) return;
  throw Error((folder / frame.manifest.filesOf(0, frame.frame).color).string() + ": frame " + std::to_string(frame.frame) + " is " +
              frame.sizes().text() + ", frame 0 " + first.text() + " (a sequence keeps one size)");
}

DepthEncoding sequenceDepthEncoding(const SosDataset& first, std::optional<double> near) {
  if (first.manifest.depthEncoding.type == DepthEncodingType::InverseU16 && !near) return first.manifest.depthEncoding;
  if (!near) {
    float nearest = std::numeric_limits<float>::infinity();
    for (const auto& p : first.panoramas)
      for (float d : p.depth.values) nearest = std::min(nearest, d);
    near = std::isfinite(nearest) ? 0.9 * nearest : 1.0;
  }
  DepthEncoding e = DepthEncoding::inverseU16(*near, INFINITY);
  e.validate();
  return e;
}

namespace {

// Panorama i's file names: "<base><suffix><ext>" for colour and "<base>_depth<suffix><ext>" for depth.
PanoramaFiles panoramaFiles(size_t i, const std::string& suffix, const DatasetWriteOptions& options, const DepthEncoding& encoding) {
  const std::string base(panoramaName(kPanoramas[i]));
  const bool inverse = encoding.type == DepthEncodingType::InverseU16;
  return {base + suffix + options.colorExtension, base + "_depth" + suffix + (inverse ? ".png" : ".exr")};
}

void writePanoramaFiles(const fs::path& staging, const PanoramaImages& p, const PanoramaFiles& files, const DepthEncoding& encoding) {
  writeColorImage(staging / files.color, p.color);
  if (encoding.type == DepthEncodingType::InverseU16) {
    std::vector<std::uint16_t> codes(p.depth.values.size());
    for (size_t k = 0; k < codes.size(); ++k) codes[k] = encodeInverseU16(p.depth.values[k], encoding);
    writeU16Image(staging / files.depth, p.depth.width, p.depth.height, codes);
  } else {
    writeFloatImage(staging / files.depth, p.depth);
  }
}

void writeManifest(const fs::path& staging, const SosManifest& manifest) {
  std::ofstream out(staging / "sos.json", std::ios::binary);
  out << serializeSosManifest(manifest);
  out.close();
  if (!out) throw Error((staging / "sos.json").string() + ": write failed");
}

constexpr const char* kSequenceSuffix = "_%05d";

}  // namespace

void writeSosDatasetFiles(const fs::path& staging, SosDataset& dataset, const DatasetWriteOptions& options) {
  dataset.manifest.depthEncoding.validate();
  dataset.manifest.params.validate();
  validateSosDataset(dataset, staging.string());
  dataset.manifest.sequence.reset();  // one frame, written as a still
  dataset.frame = 0;
  for (size_t i = 0; i < 4; ++i) {
    dataset.manifest.panoramas[i] = panoramaFiles(i, "", options, dataset.manifest.depthEncoding);
    writePanoramaFiles(staging, dataset.panoramas[i], dataset.manifest.panoramas[i], dataset.manifest.depthEncoding);
  }
  writeManifest(staging, dataset.manifest);
}

void writeSosSequenceFrame(const fs::path& staging, const SosDataset& frame, std::int64_t index, const DatasetWriteOptions& options) {
  frame.manifest.depthEncoding.validate();
  validateSosDataset(frame, staging.string());
  for (size_t i = 0; i < 4; ++i) {
    const PanoramaFiles patterns = panoramaFiles(i, kSequenceSuffix, options, frame.manifest.depthEncoding);
    writePanoramaFiles(staging, frame.panoramas[i], {framePatternName(patterns.color, index), framePatternName(patterns.depth, index)},
                       frame.manifest.depthEncoding);
  }
}

void writeSosSequenceManifest(const fs::path& staging, SosManifest manifest, const SequenceInfo& sequence, const DatasetWriteOptions& options) {
  manifest.params.validate();
  for (size_t i = 0; i < 4; ++i) manifest.panoramas[i] = panoramaFiles(i, kSequenceSuffix, options, manifest.depthEncoding);
  manifest.sequence = sequence;
  // What the reader will check, checked before the manifest claims the files.
  const std::string text = serializeSosManifest(manifest);
  parseSosManifest(std::as_bytes(std::span(text)), (staging / "sos.json").string());
  writeManifest(staging, manifest);
}

void writeSosDataset(const fs::path& folder, SosDataset dataset, const DatasetWriteOptions& options) {
  StagingDirectory staging(folder);
  writeSosDatasetFiles(staging.path(), dataset, options);
  staging.commit();
}

}  // namespace sosvr
