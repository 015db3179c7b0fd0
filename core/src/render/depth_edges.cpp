#include "sosvr/core/render/depth_edges.hpp"

#include <algorithm>
#include <cmath>

namespace sosvr {

namespace {

bool isEdge(float a, float b) {
  const bool finiteA = std::isfinite(a), finiteB = std::isfinite(b);
  if (finiteA != finiteB) return true;
  if (!finiteA) return false;
  return std::abs(a - b) > kDepthEdgeJump * std::min(a, b);
}

}  // namespace

bool DepthEdges::tileHasEdge(int tx, int ty) const {
  const int j1 = std::min(width, (tx + 1) * kSplatTileSize), i1 = std::min(height, (ty + 1) * kSplatTileSize);
  for (int i = ty * kSplatTileSize; i < i1; ++i)
    for (int j = tx * kSplatTileSize; j < j1; ++j)
      if (at(j, i)) return true;
  return false;
}

DepthEdges depthEdges(const DepthImage& depth, int factor) {
  DepthEdges out;
  out.factor = factor;
  out.width = (depth.width + factor - 1) / factor;
  out.height = (depth.height + factor - 1) / factor;
  out.flags.assign(static_cast<size_t>(out.width) * out.height, 0);
  auto mark = [&](int x, int y) { out.flags[static_cast<size_t>(y / factor) * out.width + x / factor] = 1; };
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const float d = depth.at(x, y);
      const int right = x + 1 == depth.width ? 0 : x + 1;
      if (isEdge(d, depth.at(right, y))) mark(x, y), mark(right, y);
      if (y + 1 < depth.height && isEdge(d, depth.at(x, y + 1))) mark(x, y), mark(x, y + 1);
    }
  // Grown by one sample (the right and left neighbours across the seam): a downsampled point reaches up to a texel
  // past its block, and next to an edge that texel may belong to the other surface.
  const std::vector<std::uint8_t> core = out.flags;
  for (int i = 0; i < out.height; ++i)
    for (int j = 0; j < out.width; ++j) {
      bool any = false;
      for (int di = -1; di <= 1 && !any; ++di)
        for (int dj = -1; dj <= 1 && !any; ++dj) {
          const int ii = i + di, jj = (j + dj + out.width) % out.width;
          any = ii >= 0 && ii < out.height && core[static_cast<size_t>(ii) * out.width + jj] != 0;
        }
      out.flags[static_cast<size_t>(i) * out.width + j] = any;
    }
  return out;
}

void forEachSplatSample(const DepthImage& depth, int factor, EdgeDensity density,
                        const std::function<void(int x, int y, int factor)>& visit) {
  const bool split = factor > 1 && density == EdgeDensity::Full;
  const DepthEdges edges = split ? depthEdges(depth, factor) : DepthEdges{};
  for (int i = 0; i * factor < depth.height; ++i)
    for (int j = 0; j * factor < depth.width; ++j)
      if (!split || !edges.at(j, i))
        visit(splatTexel(j, factor, depth.width), splatTexel(i, factor, depth.height), factor);
  if (!split) return;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x)
      if (edges.at(x / factor, y / factor)) visit(x, y, 1);
}

}  // namespace sosvr
