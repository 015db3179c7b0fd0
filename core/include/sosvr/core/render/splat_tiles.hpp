#pragma once
// Per-tile depth bounds of a panorama's (downsampled) depth samples: what the splat culls by (tiles outside the eye's
// frustum or wholly far field are not drawn). Built from the depth the GPU holds, on any thread: a sequence's decode
// thread builds them for each frame.
#include <array>
#include <vector>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/render/depth_edges.hpp"

namespace sosvr {

/// Depth bounds of one tile of (downsampled) depth samples.
struct DepthTile {
  float nearest = 0.0f;  ///< smallest finite depth; +∞ when the tile holds none
  float farthest = 0.0f; ///< largest finite depth
};

/// Tiles of kSplatTileSize² samples over a panorama's depth grid at one downsampling factor, row-major.
struct TileGrid {
  int factor = 1;
  int samplesX = 0, samplesY = 0;  ///< downsampled samples per axis
  int tilesX = 0, tilesY = 0;
  std::vector<DepthTile> tiles;
};

inline constexpr std::array<int, 4> kDepthFactors = {1, 2, 4, 8};
using TileGrids = std::array<TileGrid, kDepthFactors.size()>;

/// The grid at `factor`, each sample read where the splat shader reads it (splatTexel).
TileGrid buildTileGrid(const DepthImage& depth, int factor);
/// The grids at every factor of kDepthFactors.
TileGrids buildTileGrids(const DepthImage& depth);

}  // namespace sosvr
