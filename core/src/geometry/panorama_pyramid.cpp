#include "sosvr/core/geometry/panorama_pyramid.hpp"

#include <algorithm>

namespace sosvr {

int levelCount(int width, int height) {
  int levels = 1;
  for (int side = std::max(width, height); side > 1; side >>= 1) ++levels;
  return levels;
}

namespace {

ColorImage halved(const ColorImage& src) {
  ColorImage dst(std::max(1, src.width >> 1), std::max(1, src.height >> 1));
  // A side already 1 texel long keeps its one texel (both taps read it).
  const int stepX = src.width > 1 ? 1 : 0, stepY = src.height > 1 ? 1 : 0;
  for (int y = 0; y < dst.height; ++y) {
    const int y0 = y * (stepY + 1);
    for (int x = 0; x < dst.width; ++x) {
      const int x0 = x * (stepX + 1);
      dst.set(x, y, 0.25f * (src.at(x0, y0) + src.at(x0 + stepX, y0) + src.at(x0, y0 + stepY) + src.at(x0 + stepX, y0 + stepY)));
    }
  }
  return dst;
}

}  // namespace

std::vector<ColorImage> coarserLevels(const ColorImage& base) {
  std::vector<ColorImage> levels;
  const int count = levelCount(base.width, base.height);
  levels.reserve(static_cast<size_t>(std::max(0, count - 1)));
  for (int level = 1; level < count; ++level) levels.push_back(halved(level == 1 ? base : levels.back()));
  return levels;
}

}  // namespace sosvr
