#include "data/dataset_files.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <vector>

#include "sosvr/core/data/frame_pattern.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/render/parallel_rows.hpp"
#include "sosvr/core/video/video_frame_images.hpp"

namespace sosvr {

namespace fs = std::filesystem;

DatasetFrameFiles findDatasetFrameFiles(const fs::path& folder, std::int64_t frame) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(folder.string() + ": dataset folder not found");
  const fs::path manifestPath = folder / "sos.json";
  DatasetFrameFiles out;
  out.manifest = parseSosManifest(readFileBytes(manifestPath), manifestPath.string());
  out.frame = frame;
  for (size_t i = 0; i < 4; ++i) {
    PanoramaFiles files;
    try {
      files = out.manifest.filesOf(i, frame);
    } catch (const Error& e) {
      throw Error(manifestPath.string() + ": " + e.what());
    }
    out.paths[2 * i] = folder / files.color;
    out.paths[2 * i + 1] = folder / files.depth;
  }
  // A sequence's file without a frame placeholder is a video stream.
  for (size_t i = 0; i < 8; ++i) {
    const PanoramaFiles& named = out.manifest.panoramas[i / 2];
    out.video[i] = out.manifest.sequence && isVideoStreamName(i % 2 == 0 ? named.color : named.depth);
  }
  return out;
}

namespace {

// The image files among `files` decoded on parallel threads; a video slot stays empty.
std::array<DecodedImage, 8> decodeDatasetImages(const DatasetFrameFiles& files, EightBitSamples eightBit) {
  std::vector<fs::path> imagePaths;
  for (size_t i = 0; i < 8; ++i)
    if (!files.video[i]) imagePaths.push_back(files.paths[i]);
  std::vector<DecodedImage> decodedImages = decodeImageFiles(imagePaths, ImageLimits{}, eightBit);
  std::array<DecodedImage, 8> decoded;
  for (size_t i = 0, next = 0; i < 8; ++i)
    if (!files.video[i]) decoded[i] = std::move(decodedImages[next++]);
  return decoded;
}

DepthImage decodeDepthImage(DecodedImage&& image, const DepthEncoding& encoding, const std::string& name) {
  if (image.channels != 1)
    throw Error(name + ": depth needs 1 channel, found " + std::to_string(image.channels));
  if (encoding.type == DepthEncodingType::Distance) {
    if (!image.storedAsFloat) throw Error(name + ": distance depth must be stored as float (EXR or float TIFF)");
    DepthImage depth;
    depth.width = image.width;
    depth.height = image.height;
    depth.values = std::move(image.samples);
    return depth;
  }
  if (image.storedAsFloat || image.bitsPerSample != 16)
    throw Error(name + ": inverse_u16 depth must be a 16-bit integer image, found " + std::to_string(image.bitsPerSample) + "-bit" +
                (image.storedAsFloat ? " float" : ""));
  DepthImage depth(image.width, image.height);
  for (size_t i = 0; i < depth.values.size(); ++i)
    depth.values[i] = decodeInverseU16(static_cast<std::uint16_t>(std::lround(image.samples[i] * 65535.0f)), encoding);
  return depth;
}

std::int64_t framesOf(const DatasetFrameFiles& files) { return files.manifest.sequence ? files.manifest.sequence->frames : 1; }

}  // namespace

void readDatasetFrame(const DatasetFrameFiles& files, EightBitSamples eightBit, SosReadTimes* times,
                      const std::function<void(size_t slot, DecodedImage&& decoded)>& convert, const std::function<void()>& validate) {
  const auto start = std::chrono::steady_clock::now();
  std::array<DecodedImage, 8> decoded = decodeDatasetImages(files, eightBit);
  const auto decodedAt = std::chrono::steady_clock::now();
  std::array<std::exception_ptr, 8> failures;
  parallelRows(8, 0, [&](int i) {
    const auto slot = static_cast<size_t>(i);
    try {
      convert(slot, std::move(decoded[slot]));
    } catch (...) {
      failures[slot] = std::current_exception();
    }
    decoded[slot] = DecodedImage{};
  });
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
  validate();
  if (times) {
    times->decodeMs = std::chrono::duration<double, std::milli>(decodedAt - start).count();
    times->convertMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - decodedAt).count();
  }
}

DepthImage slotDepth(const DatasetFrameFiles& files, size_t slot, DecodedImage&& decoded) {
  const DepthEncoding& encoding = files.manifest.depthEncoding;
  if (files.video[slot]) return depthImageOf(readVideoFrame(files.paths[slot], files.frame, framesOf(files), VideoPixels::Gray16), encoding);
  return decodeDepthImage(std::move(decoded), encoding, files.paths[slot].string());
}

ColorImage slotVideoColor(const DatasetFrameFiles& files, size_t slot) {
  return colorImageOf(readVideoFrame(files.paths[slot], files.frame, framesOf(files), VideoPixels::Yuv420p8));
}

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

void validatePanoramas(const SosManifest& manifest, std::int64_t frame, const std::array<PanoramaShape, 4>& panoramas,
                       const std::string& where) {
  const PanoramaShape& first = panoramas[0];
  const PanoramaFiles firstFiles = manifest.filesOf(0, frame);
  for (size_t i = 0; i < 4; ++i) {
    const PanoramaShape& p = panoramas[i];
    const DepthImage& depth = *p.depth;
    const PanoramaFiles files = manifest.filesOf(i, frame);
    const std::string colorName = where + "/" + files.color;
    const std::string depthName = where + "/" + files.depth;
    if (p.colorWidth != first.colorWidth || p.colorHeight != first.colorHeight)
      throw Error(colorName + ": panorama is " + sizeText(p.colorWidth, p.colorHeight) + " but " + firstFiles.color + " is " +
                  sizeText(first.colorWidth, first.colorHeight) + " (all four must share one size)");
    if (depth.width != first.depth->width || depth.height != first.depth->height)
      throw Error(depthName + ": depth is " + sizeText(depth.width, depth.height) + " but " + firstFiles.depth + " is " +
                  sizeText(first.depth->width, first.depth->height) + " (all four must share one size)");
    if (!DatasetSizes{p.colorWidth, p.colorHeight, depth.width, depth.height}.integerFactorApart())
      throw Error(depthName + ": depth " + sizeText(depth.width, depth.height) + " and colour " + sizeText(p.colorWidth, p.colorHeight) +
                  " are not one integer factor apart");
    for (size_t k = 0; k < depth.values.size(); ++k) {
      const float d = depth.values[k];
      if (std::isnan(d) || !(d > 0.0f)) {
        const int x = static_cast<int>(k % static_cast<size_t>(depth.width));
        const int y = static_cast<int>(k / static_cast<size_t>(depth.width));
        throw Error(depthName + ": " + (std::isnan(d) ? std::string("NaN") : std::to_string(d)) + " depth at pixel " +
                    std::to_string(x) + "," + std::to_string(y) + " (depth must be > 0 meters or +inf)");
      }
    }
  }
}

}  // namespace sosvr
