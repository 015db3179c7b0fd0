#include "sosvr/core/data/sos_dataset.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <fstream>
#include <limits>
#include <span>
#include <vector>

#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/staging_directory.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/render/parallel_rows.hpp"
#include "sosvr/core/data/frame_pattern.hpp"
#include "sosvr/core/video/video_frame_images.hpp"

namespace sosvr {

namespace fs = std::filesystem;

namespace {

std::string sizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

DepthImage decodeDepth(const DecodedImage& image, const DepthEncoding& encoding, const std::string& name) {
  if (image.channels != 1)
    throw Error(name + ": depth needs 1 channel, found " + std::to_string(image.channels));
  DepthImage depth(image.width, image.height);
  if (encoding.type == DepthEncodingType::Distance) {
    if (!image.storedAsFloat) throw Error(name + ": distance depth must be stored as float (EXR or float TIFF)");
    depth.values = image.samples;
  } else {
    if (image.storedAsFloat || image.bitsPerSample != 16)
      throw Error(name + ": inverse_u16 depth must be a 16-bit integer image, found " +
                  std::to_string(image.bitsPerSample) + "-bit" + (image.storedAsFloat ? " float" : ""));
    for (size_t i = 0; i < depth.values.size(); ++i)
      depth.values[i] = decodeInverseU16(static_cast<std::uint16_t>(std::lround(image.samples[i] * 65535.0f)), encoding);
  }
  return depth;
}

// Runs work(i) for the eight images on parallel threads; the first failure in image order is thrown, so the message
// does not depend on which thread finished first.
void forEachImage(const std::function<void(size_t)>& work) {
  std::array<std::exception_ptr, 8> failures;
  parallelRows(8, 0, [&](int i) {
    try {
      work(static_cast<size_t>(i));
    } catch (...) {
      failures[static_cast<size_t>(i)] = std::current_exception();
    }
  });
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

}  // namespace

bool DatasetSizes::integerFactorApart() const {
  if (colorWidth <= 0 || colorHeight <= 0 || depthWidth <= 0 || depthHeight <= 0) return false;
  if (colorWidth >= depthWidth)
    return colorWidth % depthWidth == 0 && colorHeight % depthHeight == 0 && colorWidth / depthWidth == colorHeight / depthHeight;
  return depthWidth % colorWidth == 0 && depthHeight % colorHeight == 0 && depthWidth / colorWidth == depthHeight / colorHeight;
}

std::string DatasetSizes::text() const {
  return "colour " + sizeText(colorWidth, colorHeight) + ", depth " + sizeText(depthWidth, depthHeight);
}

void validateSosDataset(const SosDataset& dataset, const std::string& where) {
  const auto& first = dataset.panoramas[0];
  const PanoramaFiles firstFiles = dataset.manifest.filesOf(0, dataset.frame);
  for (size_t i = 0; i < 4; ++i) {
    const auto& p = dataset.panoramas[i];
    const PanoramaFiles files = dataset.manifest.filesOf(i, dataset.frame);
    const std::string colorName = where + "/" + files.color;
    const std::string depthName = where + "/" + files.depth;
    if (p.color.width != first.color.width || p.color.height != first.color.height)
      throw Error(colorName + ": panorama is " + sizeText(p.color.width, p.color.height) + " but " +
                  firstFiles.color + " is " + sizeText(first.color.width, first.color.height) +
                  " (all four must share one size)");
    if (p.depth.width != first.depth.width || p.depth.height != first.depth.height)
      throw Error(depthName + ": depth is " + sizeText(p.depth.width, p.depth.height) + " but " +
                  firstFiles.depth + " is " + sizeText(first.depth.width, first.depth.height) +
                  " (all four must share one size)");
    if (!DatasetSizes{p.color.width, p.color.height, p.depth.width, p.depth.height}.integerFactorApart())
      throw Error(depthName + ": depth " + sizeText(p.depth.width, p.depth.height) + " and colour " +
                  sizeText(p.color.width, p.color.height) + " are not one integer factor apart");
    for (size_t k = 0; k < p.depth.values.size(); ++k) {
      const float d = p.depth.values[k];
      if (std::isnan(d) || !(d > 0.0f)) {
        const int x = static_cast<int>(k % static_cast<size_t>(p.depth.width));
        const int y = static_cast<int>(k / static_cast<size_t>(p.depth.width));
        throw Error(depthName + ": " + (std::isnan(d) ? std::string("NaN") : std::to_string(d)) + " depth at pixel " +
                    std::to_string(x) + "," + std::to_string(y) + " (depth must be > 0 meters or +inf)");
      }
    }
  }
}

SosDataset readSosDataset(const fs::path& folder, SosReadTimes* times, std::int64_t frame) {
  const std::string where = folder.string();
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(where + ": dataset folder not found");
  const fs::path manifestPath = folder / "sos.json";
  SosDataset dataset;
  dataset.manifest = parseSosManifest(readFileBytes(manifestPath), manifestPath.string());
  dataset.frame = frame;
  // Eight independent files: image 2k is panorama k's colour, 2k + 1 its depth.
  std::array<fs::path, 8> paths;
  for (size_t i = 0; i < 4; ++i) {
    PanoramaFiles files;
    try {
      files = dataset.manifest.filesOf(i, frame);
    } catch (const Error& e) {
      throw Error(manifestPath.string() + ": " + e.what());
    }
    paths[2 * i] = folder / files.color;
    paths[2 * i + 1] = folder / files.depth;
  }
  // A sequence's file without a frame placeholder is a video stream: its frame is decoded (and converted) on the
  // same parallel threads as the conversion of the image files.
  std::array<bool, 8> video{};
  std::vector<fs::path> imagePaths;
  for (size_t i = 0; i < 8; ++i) {
    const PanoramaFiles& named = dataset.manifest.panoramas[i / 2];
    video[i] = dataset.manifest.sequence && isVideoStreamName(i % 2 == 0 ? named.color : named.depth);
    if (!video[i]) imagePaths.push_back(paths[i]);
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<DecodedImage> decodedImages = decodeImageFiles(imagePaths);
  std::array<DecodedImage, 8> decoded;
  for (size_t i = 0, next = 0; i < 8; ++i)
    if (!video[i]) decoded[i] = std::move(decodedImages[next++]);
  const auto decodedAt = std::chrono::steady_clock::now();
  const std::int64_t frames = dataset.manifest.sequence ? dataset.manifest.sequence->frames : 1;
  forEachImage([&](size_t i) {
    PanoramaImages& p = dataset.panoramas[i / 2];
    if (video[i] && i % 2 == 0) p.color = colorImageOf(readVideoFrame(paths[i], frame, frames, VideoPixels::Yuv420p8));
    else if (video[i]) p.depth = depthImageOf(readVideoFrame(paths[i], frame, frames, VideoPixels::Gray16), dataset.manifest.depthEncoding);
    else if (i % 2 == 0) p.color = toColorImage(decoded[i], paths[i].string());
    else p.depth = decodeDepth(decoded[i], dataset.manifest.depthEncoding, paths[i].string());
    decoded[i] = DecodedImage{};
  });
  validateSosDataset(dataset, where);
  if (times) {
    times->decodeMs = std::chrono::duration<double, std::milli>(decodedAt - start).count();
    times->convertMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - decodedAt).count();
  }
  return dataset;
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
