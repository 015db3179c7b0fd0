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
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/sos_manifest.hpp"

namespace sosvr {

/// One frame's files: slot 2k is panorama k's colour, 2k + 1 its depth.
struct DatasetFrameFiles {
  SosManifest manifest;
  std::int64_t frame = 0;
  std::array<std::filesystem::path, 8> paths;
  std::array<bool, 8> video{};  ///< a sequence's video stream (its frame is decoded by the caller), not an image file
};

/// Reads `folder/sos.json` and names frame `frame`'s files; throws sosvr::Error for a missing folder or a manifest
/// parseSosManifest rejects.
DatasetFrameFiles findDatasetFrameFiles(const std::filesystem::path& folder, std::int64_t frame);

/// Reads the frame: decodes its image files on parallel threads (decodeImageFiles; SosReadTimes::decodeMs), then runs
/// convert(slot, decoded) for the eight slots on parallel threads and validate() (convertMs). `decoded` is the slot's
/// decoded file, empty for a video stream. Where several slots fail, the first in slot order is thrown, so the
/// message does not depend on which thread finished first.
void readDatasetFrame(const DatasetFrameFiles& files, EightBitSamples eightBit, SosReadTimes* times,
                      const std::function<void(size_t slot, DecodedImage&& decoded)>& convert, const std::function<void()>& validate);

/// A depth slot's distances: its video stream's frame, or its decoded file in the manifest's encoding (a distance
/// file's floats moved, not copied).
DepthImage slotDepth(const DatasetFrameFiles& files, size_t slot, DecodedImage&& decoded);
/// A colour slot's video stream frame, in linear light.
ColorImage slotVideoColor(const DatasetFrameFiles& files, size_t slot);

/// What validation reads of a panorama: its colour's size and its depth.
struct PanoramaShape {
  int colorWidth = 0, colorHeight = 0;
  const DepthImage* depth = nullptr;
};

/// validateSosDataset over the four panoramas' shapes.
void validatePanoramas(const SosManifest& manifest, std::int64_t frame, const std::array<PanoramaShape, 4>& panoramas,
                       const std::string& where);

/// validatePanoramas of a Frame (SosDataset or SosTexels).
template <class Frame>
void validateFrame(const Frame& frame, const std::string& where) {
  std::array<PanoramaShape, 4> shapes;
  for (size_t k = 0; k < 4; ++k)
    shapes[k] = {frame.panoramas[k].color.width, frame.panoramas[k].color.height, &frame.panoramas[k].depth};
  validatePanoramas(frame.manifest, frame.frame, shapes, where);
}

/// "64x32".
std::string sizeText(int width, int height);

/// Frame `frame` of the dataset in `folder` as a Frame (SosDataset or SosTexels: a manifest, four panoramas of colour
/// and depth, a frame index): `color(files, slot, decoded)` makes a colour slot's image in Frame's type; the depth,
/// the checks, the messages and the timing are the same for both.
template <class Frame, class Color>
Frame readDatasetFrameAs(const std::filesystem::path& folder, SosReadTimes* times, std::int64_t frame, EightBitSamples eightBit,
                         const Color& color) {
  const DatasetFrameFiles files = findDatasetFrameFiles(folder, frame);
  Frame out;
  out.manifest = files.manifest;
  out.frame = frame;
  readDatasetFrame(
      files, eightBit, times,
      [&](size_t slot, DecodedImage&& decoded) {
        auto& p = out.panoramas[slot / 2];
        if (slot % 2 == 1) p.depth = slotDepth(files, slot, std::move(decoded));
        else p.color = color(files, slot, std::move(decoded));
      },
      [&] { validateFrame(out, folder.string()); });
  return out;
}

}  // namespace sosvr
