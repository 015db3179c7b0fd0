#pragma once
// sos.json, the manifest of an SOS dataset (DESIGN.md "Files"), parsed and written as pure functions over text.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "sosvr/core/data/depth_encoding.hpp"
#include "sosvr/core/geometry/sos_params.hpp"
#include "sosvr/core/playback/frame_rate.hpp"

namespace sosvr {

/// The file names of one panorama, relative to the dataset folder.
struct PanoramaFiles {
  std::string color;
  std::string depth;
};

/// sos.json's optional "sequence": the dataset is a sequence of frames of one rig, each panorama's colour and depth
/// named by a frame pattern (frame_pattern.hpp) in "panoramas". docs/sequences.md specifies the fields.
struct SequenceInfo {
  FrameRate rate;                ///< "fps": "30000/1001" or 30
  std::int64_t frames = 1;       ///< "frames": 1 to kMaxSequenceFrames
  std::int64_t firstNumber = 0;  ///< "first": the number the patterns give frame 0 (default 0)
  bool sceneMoves = false;       ///< "scene_moves": frame k is the manifest's "scene" at k/fps s into its motion
};

inline constexpr std::int64_t kMaxSequenceFrames = 10'000'000;

/// Everything sos.json says. Panoramas in kPanoramas order: top_left, top_right, bottom_left, bottom_right.
struct SosManifest {
  int version = 1;
  SosParams params;
  std::array<PanoramaFiles, 4> panoramas;
  DepthEncoding depthEncoding;
  std::string scene;  ///< the built-in scene it was made from, if any (lets tools recompute ground truth)
  std::uint64_t sceneSeed = 1;  ///< and that scene's layout seed
  std::optional<SequenceInfo> sequence;  ///< a sequence; none: a still dataset

  /// Panorama k's colour and depth file names for `frame` (the names themselves for a still, frame 0). Throws
  /// sosvr::Error for a frame outside the sequence.
  PanoramaFiles filesOf(size_t k, std::int64_t frame) const;
  /// The time into the scene's motion that `frame` shows: frame/fps for a sequence whose scene moves, else 0.
  double sceneSeconds(std::int64_t frame) const;
};

inline constexpr int kSosFormatVersion = 1;

/// Parses sos.json. Throws sosvr::Error naming `source` (and the line for JSON syntax errors) for bad JSON, a wrong
/// "format", an unsupported version, unknown profile or encoding, missing or mistyped fields, or invalid values.
SosManifest parseSosManifest(std::span<const std::byte> json, const std::string& source);

/// The manifest as indented JSON text.
std::string serializeSosManifest(const SosManifest& manifest);

}  // namespace sosvr
