#pragma once
// What readSosDataset and readSosTexels share: one frame's eight files named by sos.json, the image files among them
// decoded on parallel threads, depth decoded to distances, and the checks of sizes and depth values.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_manifest.hpp"

namespace sosvr {

/// One frame's files: slot 2k is panorama k's colour, 2k + 1 its depth.
struct DatasetFrameFiles {
  SosManifest manifest;
  std::array<std::filesystem::path, 8> paths;
  std::array<bool, 8> video{};  ///< a sequence's video stream (its frame is decoded by the caller), not an image file
};

/// Reads `folder/sos.json` and names frame `frame`'s files; throws sosvr::Error for a missing folder or a manifest
/// parseSosManifest rejects.
DatasetFrameFiles findDatasetFrameFiles(const std::filesystem::path& folder, std::int64_t frame);

/// The image files among `files` decoded on parallel threads (decodeImageFiles); a video slot stays empty.
std::array<DecodedImage, 8> decodeDatasetImages(const DatasetFrameFiles& files, EightBitSamples eightBit);

/// A decoded depth file as distances in the manifest's encoding; a distance file's floats are moved, not copied.
DepthImage decodeDepthImage(DecodedImage&& image, const DepthEncoding& encoding, const std::string& name);

/// Runs work(i) for the eight slots on parallel threads; the first failure in slot order is thrown, so the message
/// does not depend on which thread finished first.
void forEachDatasetImage(const std::function<void(size_t)>& work);

/// What validation reads of a panorama: its colour's size and its depth.
struct PanoramaShape {
  int colorWidth = 0, colorHeight = 0;
  const DepthImage* depth = nullptr;
};

/// validateSosDataset over the four panoramas' shapes.
void validatePanoramas(const SosManifest& manifest, std::int64_t frame, const std::array<PanoramaShape, 4>& panoramas,
                       const std::string& where);

}  // namespace sosvr
