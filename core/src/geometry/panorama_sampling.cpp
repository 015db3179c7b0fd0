#include "sosvr/core/geometry/panorama_sampling.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace sosvr {

namespace {

int wrapX(int x, int w) { return ((x % w) + w) % w; }
int clampY(int y, int h) { return std::clamp(y, 0, h - 1); }

glm::dvec3 texel(const ColorImage& img, int x, int y) { return glm::dvec3(img.at(wrapX(x, img.width), clampY(y, img.height))); }

// Catmull-Rom weights for the four taps around a sample at fraction f.
void cubicWeights(double f, double w[4]) {
  const double f2 = f * f, f3 = f2 * f;
  w[0] = -0.5 * f3 + f2 - 0.5 * f;
  w[1] = 1.5 * f3 - 2.5 * f2 + 1.0;
  w[2] = -1.5 * f3 + 2.0 * f2 + 0.5 * f;
  w[3] = 0.5 * f3 - 0.5 * f2;
}

}  // namespace

glm::dvec3 sampleColor(const ColorImage& img, double x, double y, LookupFilter filter) {
  if (filter == LookupFilter::Nearest) return texel(img, static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
  const double sx = x - 0.5, sy = y - 0.5;
  const int x0 = static_cast<int>(std::floor(sx)), y0 = static_cast<int>(std::floor(sy));
  const double fx = sx - x0, fy = sy - y0;
  if (filter == LookupFilter::Bilinear) {
    return glm::mix(glm::mix(texel(img, x0, y0), texel(img, x0 + 1, y0), fx),
                    glm::mix(texel(img, x0, y0 + 1), texel(img, x0 + 1, y0 + 1), fx), fy);
  }
  double wx[4], wy[4];
  cubicWeights(fx, wx);
  cubicWeights(fy, wy);
  glm::dvec3 sum(0.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) sum += wx[i] * wy[j] * texel(img, x0 - 1 + i, y0 - 1 + j);
  // Catmull-Rom overshoots at edges; negative light is never right.
  return glm::max(sum, glm::dvec3(0.0));
}

float nearestDepth(const DepthImage& depth, double x, double y) {
  return depth.at(wrapX(static_cast<int>(std::floor(x)), depth.width), clampY(static_cast<int>(std::floor(y)), depth.height));
}

double interpolatedDepth(const DepthImage& depth, double x, double y, double tolerance) {
  const double sx = x - 0.5, sy = y - 0.5;
  const int x0 = static_cast<int>(std::floor(sx)), y0 = static_cast<int>(std::floor(sy));
  const double fx = sx - x0, fy = sy - y0;
  double d[4];
  for (int k = 0; k < 4; ++k) d[k] = depth.at(wrapX(x0 + (k & 1), depth.width), clampY(y0 + (k >> 1), depth.height));
  const double lo = std::min({d[0], d[1], d[2], d[3]}), hi = std::max({d[0], d[1], d[2], d[3]});
  if (!std::isfinite(hi) || hi > lo * (1.0 + tolerance)) return nearestDepth(depth, x, y);
  return (1 - fy) * ((1 - fx) * d[0] + fx * d[1]) + fy * ((1 - fx) * d[2] + fx * d[3]);
}

}  // namespace sosvr
