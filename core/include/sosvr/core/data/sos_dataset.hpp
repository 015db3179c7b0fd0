#pragma once
// An SOS dataset: sos.json plus four colour and four depth panoramas, read and validated, or written all-or-nothing.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/data/sos_manifest.hpp"

namespace sosvr {

/// One panorama in memory: linear colour and distance along each ray (+∞ allowed). Depth may be smaller or larger
/// than colour by one integer factor shared by both axes.
struct PanoramaImages {
  ColorImage color;
  DepthImage depth;
};

/// The sizes all four panoramas share (validateSosDataset), which a sequence keeps from frame to frame.
struct DatasetSizes {
  int colorWidth = 0, colorHeight = 0, depthWidth = 0, depthHeight = 0;
  bool operator==(const DatasetSizes&) const = default;
  bool integerFactorApart() const;  ///< colour and depth one integer factor apart on both axes (1 included)
  std::string text() const;  ///< "colour 64x32, depth 32x16"
};

/// A dataset in memory; panoramas in kPanoramas order. Of a sequence, one frame.
struct SosDataset {
  SosManifest manifest;
  std::array<PanoramaImages, 4> panoramas;
  std::int64_t frame = 0;  ///< which frame of manifest.sequence these are (0 for a still)

  int colorWidth() const { return panoramas[0].color.width; }
  int colorHeight() const { return panoramas[0].color.height; }
  int depthWidth() const { return panoramas[0].depth.width; }
  int depthHeight() const { return panoramas[0].depth.height; }
  DatasetSizes sizes() const { return {colorWidth(), colorHeight(), depthWidth(), depthHeight()}; }
};

/// Wall time of readSosDataset's phases, milliseconds: reading and decoding the eight files (in parallel), and
/// converting them to linear colour and distances (in parallel), validation included.
struct SosReadTimes {
  double decodeMs = 0.0;
  double convertMs = 0.0;
};

/// Reads `folder/sos.json` and its eight images, decoding them on parallel threads. Throws sosvr::Error with one line
/// naming the file and the problem: a missing or unreadable file, a truncated image, wrong channel count, panoramas of
/// different sizes, colour and depth sizes not an integer factor apart, NaN, negative or zero depth, or anything
/// parseSosManifest rejects; where several files are bad, the first in kPanoramas order (colour before depth).
/// Of a sequence (sos.json's "sequence"), frame `frame` is read; of a still, frame 0 is the only one.
SosDataset readSosDataset(const std::filesystem::path& folder, SosReadTimes* times = nullptr, std::int64_t frame = 0);

/// Throws sosvr::Error naming the first inconsistency of sizes or depth values (what readSosDataset checks after
/// decoding); `where` prefixes every message.
void validateSosDataset(const SosDataset& dataset, const std::string& where);

/// Throws sosvr::Error naming frame `frame`'s first colour file (under `folder`) unless its sizes are `first`'s:
/// a sequence keeps frame 0's sizes.
void requireSequenceSizes(const SosDataset& frame, const DatasetSizes& first, const std::filesystem::path& folder);

/// The inverse_u16 encoding a sequence's depth codes use when streamed (video, the GPU): the dataset's own when it is
/// inverse_u16, else one from nine tenths of `first`'s nearest depth (a nearer later frame clamps) to infinity;
/// `near` overrides the near plane.
DepthEncoding sequenceDepthEncoding(const SosDataset& first, std::optional<double> near = std::nullopt);

/// Options for writing: the colour file type (".png", ".jpg", ".tif" or ".exr"). Depth goes to ".exr" for `distance`,
/// 16-bit ".png" for `inverse_u16`.
struct DatasetWriteOptions {
  std::string colorExtension = ".png";
};

/// Writes the dataset into `folder`, replacing it only when every file was written (StagingDirectory). The manifest's
/// file names are set to top_left.png, top_left_depth.exr and so on; a sequence's frame is written as a still.
void writeSosDataset(const std::filesystem::path& folder, SosDataset dataset, const DatasetWriteOptions& options = {});

/// As writeSosDataset, writing into an already-created staging folder (the caller commits), so that more files can
/// join the same all-or-nothing write.
void writeSosDatasetFiles(const std::filesystem::path& staging, SosDataset& dataset, const DatasetWriteOptions& options);

/// Writes `frame`'s panoramas as frame `index` of an image sequence into `staging`: top_left_00000.png,
/// top_left_depth_00000.png (or .exr for distance depth) and so on, in `frame`'s depth encoding.
void writeSosSequenceFrame(const std::filesystem::path& staging, const SosDataset& frame, std::int64_t index,
                           const DatasetWriteOptions& options = {});
/// Writes the sos.json of an image sequence written by writeSosSequenceFrame: `manifest` (the first frame's) with
/// the frame patterns and `sequence`. Throws sosvr::Error for a manifest that would not read back.
void writeSosSequenceManifest(const std::filesystem::path& staging, SosManifest manifest, const SequenceInfo& sequence,
                              const DatasetWriteOptions& options = {});

}  // namespace sosvr
