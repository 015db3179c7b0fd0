#pragma once
// An SOS dataset as the GPU takes it: colour as 8-bit sRGB codes (what GL_SRGB8 textures hold and the sampler
// decodes), depth as distances (the CPU builds the splat's tiles and edges from them). Read from 8-bit colour files,
// the codes are the files' own: no linear floats are made on the way to the textures.
#include <array>
#include <cstdint>
#include <filesystem>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/srgb_image.hpp"

namespace sosvr {

struct PanoramaTexels {
  SrgbImage color;
  DepthImage depth;
};

/// The textures' contents of a dataset frame; panoramas in kPanoramas order.
struct SosTexels {
  SosManifest manifest;
  std::array<PanoramaTexels, 4> panoramas;
  std::int64_t frame = 0;

  int colorWidth() const { return panoramas[0].color.width; }
  int colorHeight() const { return panoramas[0].color.height; }
  DatasetSizes sizes() const {
    return {panoramas[0].color.width, panoramas[0].color.height, panoramas[0].depth.width, panoramas[0].depth.height};
  }
};

/// A dataset in memory as texels: its linear colour to the nearest 8-bit sRGB codes (on parallel threads), its depth
/// as it is.
SosTexels toSosTexels(const SosDataset& dataset);

/// readSosDataset's files, checks and messages, read as texels: 8-bit colour files give their codes as stored
/// (exactly toSosTexels(readSosDataset(...))'s, in a quarter of the memory and without the conversions); 16-bit and
/// float colour and video frames go through linear light as readSosDataset reads them.
SosTexels readSosTexels(const std::filesystem::path& folder, SosReadTimes* times = nullptr, std::int64_t frame = 0);

}  // namespace sosvr
