#include "sosvr/core/render/supersampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <glm/common.hpp>

#include "sosvr/core/error.hpp"

namespace sosvr {

int supersamplingFactor(const RenderSettings& settings) {
  return settings.eyeScale > 1.0 ? static_cast<int>(settings.eyeScale) : 1;
}

namespace {

// Catmull-Rom at the midpoint between texels a and a + 1 on both axes (weights −1/16, 9/16, 9/16, −1/16), edges clamped.
glm::dvec3 catmullRomCentre(const ColorImage& c, int ax, int ay) {
  constexpr std::array<double, 4> w{-1.0 / 16, 9.0 / 16, 9.0 / 16, -1.0 / 16};
  glm::dvec3 sum(0.0);
  for (int j = 0; j < 4; ++j) {
    glm::dvec3 row(0.0);
    for (int i = 0; i < 4; ++i) {
      const int x = std::clamp(ax + i - 1, 0, c.width - 1), y = std::clamp(ay + j - 1, 0, c.height - 1);
      row += w[static_cast<size_t>(i)] * glm::dvec3(c.at(x, y));
    }
    sum += w[static_cast<size_t>(j)] * row;
  }
  return glm::max(sum, glm::dvec3(0.0));  // the negative lobes can undershoot below black
}

}  // namespace

ColorImage reduceSupersampled(const ColorImage& color, const DepthImage& distance, int factor, double depthTolerance) {
  if (factor < 1 || color.width % factor || color.height % factor || distance.width != color.width || distance.height != color.height)
    throw Error("supersampling: a " + std::to_string(color.width) + "x" + std::to_string(color.height) +
                " eye is not a whole multiple of factor " + std::to_string(factor) + " (or its distance differs in size)");
  ColorImage out(color.width / factor, color.height / factor);
  for (int oy = 0; oy < out.height; ++oy)
    for (int ox = 0; ox < out.width; ++ox) {
      const int bx = ox * factor, by = oy * factor;
      double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
      glm::dvec3 box(0.0);
      for (int y = by; y < by + factor; ++y)
        for (int x = bx; x < bx + factor; ++x) {
          lo = std::min(lo, static_cast<double>(distance.at(x, y)));
          hi = std::max(hi, static_cast<double>(distance.at(x, y)));
          box += glm::dvec3(color.at(x, y));
        }
      glm::dvec3 c;
      if (hi > lo * (1.0 + depthTolerance)) c = box / static_cast<double>(factor * factor);  // +∞ beside finite too
      else if (factor % 2 == 0) c = catmullRomCentre(color, bx + factor / 2 - 1, by + factor / 2 - 1);
      else c = glm::dvec3(color.at(bx + factor / 2, by + factor / 2));
      out.set(ox, oy, glm::vec3(c));
    }
  return out;
}

}  // namespace sosvr
