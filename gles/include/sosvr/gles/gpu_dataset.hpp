#pragma once
// An SOS dataset on the GPU: sRGB colour textures (decoded to linear by the sampler), depth as 16-bit inverse distance
// (R16UI, the default: parallax error independent of distance) or float distance (R32F), and per-tile depth bounds
// for culling. Reports the GPU memory it holds.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "sosvr/core/data/depth_encoding.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/render/depth_edges.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/core/render/splat_tiles.hpp"
#include "sosvr/gles/buffer.hpp"
#include "sosvr/gles/texture.hpp"

namespace sosvr::gles {

enum class GpuDepthFormat { InverseU16, Float };
/// Whether the colour textures carry their mip chain (for RenderSettings::footprint; a third more colour memory).
enum class ColorLevels { Base, MipChain };
/// Whether the dataset keeps a CPU copy of the colour it uploaded, quantized as the GPU sees it (quantizedReference):
/// the tests that hold the GPU to the CPU reference need it; rendering does not, and a 4096×2048 SOS's colour in
/// floats is 403 MB. The quantized depth is kept either way (the edge-density split reads it).
enum class CpuReference { Omit, Keep };

/// The colour levels the settings read: the chain only where a footprint lookup needs it.
ColorLevels colorLevelsFor(const RenderSettings& settings);

inline constexpr int kTileSize = kSplatTileSize;

/// One panorama's textures and tile grids (for factors 1, 2, 4).
struct GpuPanorama {
  Texture2D color{NoCreate};
  Texture2D depth{NoCreate};
  TileGrids tiles;
  const TileGrid& tilesFor(int factor) const;
};

/// Splat vertex ids of one tile grid (the splat shader's numbering: tile by tile, kTileSize² ids per tile), listed
/// for an indexed draw in tile order, with the first entry of each tile (tiles + 1 entries).
struct SampleList {
  Buffer ids{NoCreate};  ///< GL_ELEMENT_ARRAY_BUFFER of GLuint
  std::vector<std::uint32_t> tileStart;
  std::uint32_t count(int firstTile, int tiles) const { return tileStart[static_cast<size_t>(firstTile + tiles)] - tileStart[static_cast<size_t>(firstTile)]; }
};

/// One panorama's splat split at its depth edges (EdgeDensity::Full, depth_edges.hpp) for a downsampling factor:
/// the finite samples of the factor's grid away from edges, and every finite texel of the edge samples' blocks.
struct GpuDepthEdges {
  SampleList downsampled;
  SampleList full;
};

/// Wall time of the upload's phases, milliseconds: converting to the texture formats (and the tile bounds), on
/// parallel threads, and handing the textures to the driver.
struct GpuUploadTimes {
  double convertMs = 0.0;
  double uploadMs = 0.0;
};

class GpuSosDataset {
 public:
  /// Uploads every panorama's texels (the colour codes as they are); throws GlError when the driver refuses a texture
  /// (out of memory, too large).
  explicit GpuSosDataset(const SosTexels& texels, GpuDepthFormat depthFormat = GpuDepthFormat::InverseU16,
                         ColorLevels colorLevels = ColorLevels::Base, CpuReference reference = CpuReference::Omit);
  GpuSosDataset(const SosTexels& texels, ColorLevels colorLevels) : GpuSosDataset(texels, GpuDepthFormat::InverseU16, colorLevels) {}
  /// A dataset in memory, its linear colour encoded to sRGB codes first (toSosTexels; uploadTimes() leaves that out).
  explicit GpuSosDataset(const SosDataset& dataset, GpuDepthFormat depthFormat = GpuDepthFormat::InverseU16,
                         ColorLevels colorLevels = ColorLevels::Base, CpuReference reference = CpuReference::Omit)
      : GpuSosDataset(toSosTexels(dataset), depthFormat, colorLevels, reference) {}
  GpuSosDataset(const SosDataset& dataset, ColorLevels colorLevels)
      : GpuSosDataset(dataset, GpuDepthFormat::InverseU16, colorLevels) {}
  GpuSosDataset(const SosDataset& dataset, CpuReference reference)
      : GpuSosDataset(dataset, GpuDepthFormat::InverseU16, ColorLevels::Base, reference) {}

  /// A sequence's dataset, streamed (SequenceUpload fills it frame by frame): textures of the sizes, colour renderable
  /// (GL_SRGB8_ALPHA8, written by the upload's Y'CbCr conversion), depth R16UI holding `encoding`'s codes. Holds no
  /// CPU copy: quantizedReference() is empty and the edge-density split is not available.
  GpuSosDataset(const SosParams& params, const DatasetSizes& sizes, const DepthEncoding& encoding, ColorLevels colorLevels);
  /// Panorama textures of a streamed dataset's sizes and formats (for the set the upload writes while this one is drawn).
  std::array<GpuPanorama, 4> makeStreamedPanoramas() const;
  /// Exchanges the panoramas (textures and tile grids) with `other`: the streaming upload's double buffer.
  void swapPanoramas(std::array<GpuPanorama, 4>& other) { panoramas_.swap(other); }
  bool streamed() const { return streamed_; }

  const SosParams& params() const { return params_; }
  const GpuPanorama& panorama(int k) const { return panoramas_[static_cast<size_t>(k)]; }
  GpuDepthFormat depthFormat() const { return depthFormat_; }
  ColorLevels colorLevels() const { return colorLevels_; }
  /// inverse_u16 on the GPU: 1/d = code·scale + offset.
  double inverseScale() const { return inverseScale_; }
  double inverseOffset() const { return inverseOffset_; }
  /// What the GPU sees, as a CPU dataset: the same quantization, for comparing with the CPU reference. Throws
  /// sosvr::Error unless built with CpuReference::Keep.
  const SosDataset& quantizedReference() const;
  /// Panorama k's splat split at its depth edges for `factor` (2, 4 or 8), built and uploaded on first use (GL's
  /// thread): only the settings that split the splat pay for it.
  const GpuDepthEdges& depthEdges(int k, int factor) const;
  /// Panorama k's finite samples of the `factor` grid (1, 2, 4 or 8), listed tile by tile, built and uploaded on first
  /// use; null where a list would skip under a tenth of the ids the drawn tiles hold (4 bytes a sample for too little)
  /// and for a streamed dataset.
  const SampleList* finiteSamples(int k, int factor) const;
  /// Bytes of GPU memory held (colour and depth textures, and the edge splits' sample lists once built).
  std::size_t memoryBytes() const { return memoryBytes_; }
  const GpuUploadTimes& uploadTimes() const { return times_; }

 private:
  SosParams params_;
  bool streamed_ = false;
  DatasetSizes sizes_;
  GpuDepthFormat depthFormat_;
  ColorLevels colorLevels_;
  std::array<GpuPanorama, 4> panoramas_;
  double inverseScale_ = 0.0, inverseOffset_ = 0.0;
  SosDataset quantized_;  // colour only with CpuReference::Keep
  bool keepsReference_ = false;
  mutable std::array<std::array<GpuDepthEdges, kDepthFactors.size() - 1>, 4> edges_;  // [panorama][factor 2, 4, 8]
  mutable std::array<std::array<std::optional<SampleList>, kDepthFactors.size()>, 4> finite_;  // [panorama][factor]; empty ids: none
  mutable std::size_t memoryBytes_ = 0;
  GpuUploadTimes times_;
};

}  // namespace sosvr::gles
