#pragma once
// sos.json, the manifest of an SOS dataset (DESIGN.md "Files"), parsed and written as pure functions over text.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "sosvr/core/data/depth_encoding.hpp"
#include "sosvr/core/geometry/sos_params.hpp"

namespace sosvr {

/// The file names of one panorama, relative to the dataset folder.
struct PanoramaFiles {
  std::string color;
  std::string depth;
};

/// Everything sos.json says. Panoramas in kPanoramas order: top_left, top_right, bottom_left, bottom_right.
struct SosManifest {
  int version = 1;
  SosParams params;
  std::array<PanoramaFiles, 4> panoramas;
  DepthEncoding depthEncoding;
  std::string scene;  ///< the built-in scene it was made from, if any (lets tools recompute ground truth)
  std::uint64_t sceneSeed = 1;  ///< and that scene's layout seed
};

inline constexpr int kSosFormatVersion = 1;

/// Parses sos.json. Throws sosvr::Error naming `source` (and the line for JSON syntax errors) for bad JSON, a wrong
/// "format", an unsupported version, unknown profile or encoding, missing or mistyped fields, or invalid values.
SosManifest parseSosManifest(std::span<const std::byte> json, const std::string& source);

/// The manifest as indented JSON text.
std::string serializeSosManifest(const SosManifest& manifest);

}  // namespace sosvr
