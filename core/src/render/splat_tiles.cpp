#include "sosvr/core/render/splat_tiles.hpp"

#include <cmath>
#include <limits>

namespace sosvr {

TileGrid buildTileGrid(const DepthImage& depth, int factor) {
  TileGrid g;
  g.factor = factor;
  g.samplesX = (depth.width + factor - 1) / factor;
  g.samplesY = (depth.height + factor - 1) / factor;
  g.tilesX = (g.samplesX + kSplatTileSize - 1) / kSplatTileSize;
  g.tilesY = (g.samplesY + kSplatTileSize - 1) / kSplatTileSize;
  g.tiles.assign(static_cast<size_t>(g.tilesX) * g.tilesY, DepthTile{std::numeric_limits<float>::infinity(), 0.0f});
  for (int i = 0; i < g.samplesY; ++i)
    for (int j = 0; j < g.samplesX; ++j) {
      const float d = depth.at(splatTexel(j, factor, depth.width), splatTexel(i, factor, depth.height));
      if (!std::isfinite(d)) continue;
      DepthTile& t = g.tiles[static_cast<size_t>(i / kSplatTileSize) * g.tilesX + j / kSplatTileSize];
      t.nearest = std::min(t.nearest, d);
      t.farthest = std::max(t.farthest, d);
    }
  return g;
}

TileGrids buildTileGrids(const DepthImage& depth) {
  TileGrids out;
  for (size_t f = 0; f < kDepthFactors.size(); ++f) out[f] = buildTileGrid(depth, kDepthFactors[f]);
  return out;
}

}  // namespace sosvr
