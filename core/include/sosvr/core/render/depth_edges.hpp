#pragma once
// Where a downsampled splat would move a silhouette: the samples of the downsampled grid whose block of texels holds
// a depth edge. With RenderSettings::edgeDensity full, those blocks are splatted at every texel and the rest at the
// downsampled density, so silhouettes stay where the full splat puts them while smooth surfaces take fewer points.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

/// Depth samples per tile side, in the splat's (downsampled) grid: the unit the GLES splat culls and draws by.
inline constexpr int kSplatTileSize = 32;
/// Neighbouring depths farther apart than this fraction of the nearer are different surfaces: the merge's default
/// depth tolerance, below which hypotheses blend as one surface.
inline constexpr double kDepthEdgeJump = 0.01;

/// The texel sample (j, i) of the grid downsampled by `factor` reads (the centre of its block, clamped at the
/// border), as the splat shader picks it.
inline int splatTexel(int j, int factor, int size) { return std::min(j * factor + factor / 2, size - 1); }

/// One flag per sample of the grid downsampled by `factor` (ceil(width / factor) × ceil(height / factor), row-major;
/// sample (j, i) stands for the texels [j·factor, (j + 1)·factor) × [i·factor, (i + 1)·factor)).
struct DepthEdges {
  int factor = 1;
  int width = 0, height = 0;
  std::vector<std::uint8_t> flags;
  bool at(int j, int i) const { return flags[static_cast<size_t>(i) * width + j] != 0; }
  /// Whether tile (tx, ty) of kSplatTileSize² samples holds an edge sample.
  bool tileHasEdge(int tx, int ty) const;
};

/// A sample is an edge where a texel of its block and that texel's right or lower neighbour (the right one across
/// the azimuth seam) form an edge, marked in the blocks of both texels: a finite depth next to a non-finite one, or
/// two finite depths more than kDepthEdgeJump apart relative to the nearer.
DepthEdges depthEdges(const DepthImage& depth, int factor);

/// The splat's points, as the texel each reads (x, y) and the factor that sizes it: every sample of the grid
/// downsampled by `factor`, or, with EdgeDensity::Full and a factor above 1, those away from edges and then every
/// texel of the edge samples' blocks (reading factor 1). Samples of any depth, non-finite ones included.
void forEachSplatSample(const DepthImage& depth, int factor, EdgeDensity density,
                        const std::function<void(int x, int y, int factor)>& visit);

}  // namespace sosvr
