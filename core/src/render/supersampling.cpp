#include "sosvr/core/render/supersampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include <glm/common.hpp>

#include "sosvr/core/error.hpp"
#include "sosvr/core/render/hole_fill.hpp"

namespace sosvr {

int supersamplingFactor(const RenderSettings& settings) {
  return settings.eyeScale > 1.0 ? static_cast<int>(settings.eyeScale) : 1;
}

namespace {

struct Texels {
  const RenderedEye& eye;
  bool hole(int x, int y) const { return eye.holes[static_cast<size_t>(y) * eye.color.width + x] != 0; }
};

// Catmull-Rom at the midpoint between texels a and a + 1 on both axes (weights −1/16, 9/16, 9/16, −1/16), edges
// clamped; false where a tap is a hole.
bool catmullRomCentre(const Texels& t, int ax, int ay, glm::dvec3& out) {
  constexpr std::array<double, 4> w{-1.0 / 16, 9.0 / 16, 9.0 / 16, -1.0 / 16};
  const ColorImage& c = t.eye.color;
  glm::dvec3 sum(0.0);
  for (int j = 0; j < 4; ++j) {
    glm::dvec3 row(0.0);
    for (int i = 0; i < 4; ++i) {
      const int x = std::clamp(ax + i - 1, 0, c.width - 1), y = std::clamp(ay + j - 1, 0, c.height - 1);
      if (t.hole(x, y)) return false;
      row += w[static_cast<size_t>(i)] * glm::dvec3(c.at(x, y));
    }
    sum += w[static_cast<size_t>(j)] * row;
  }
  out = glm::max(sum, glm::dvec3(0.0));  // the negative lobes can undershoot below black
  return true;
}

}  // namespace

RenderedEye reduceSupersampled(const RenderedEye& eye, int factor, bool holeFill, HoleFillFrom from) {
  const ColorImage& color = eye.color;
  const size_t texels = static_cast<size_t>(color.width) * color.height;
  if (factor < 1 || color.width % factor || color.height % factor || eye.distance.width != color.width ||
      eye.distance.height != color.height || eye.holes.size() != texels)
    throw Error("supersampling: a " + std::to_string(color.width) + "x" + std::to_string(color.height) +
                " eye is not a whole multiple of factor " + std::to_string(factor) + " (or its distance or holes differ in size)");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int w = color.width / factor, h = color.height / factor;
  RenderedEye out{ColorImage(w, h), DepthImage(w, h), std::vector<std::uint8_t>(static_cast<size_t>(w) * h, 0), eye.holeFraction};
  const Texels t{eye};
  for (int oy = 0; oy < h; ++oy)
    for (int ox = 0; ox < w; ++ox) {
      const int bx = ox * factor, by = oy * factor;
      const size_t o = static_cast<size_t>(oy) * w + ox;
      const int ax = bx + (factor - 1) / 2, ay = by + (factor - 1) / 2;  // the centre texel, or the first of four
      const bool centreHole =
          t.hole(ax, ay) || (factor % 2 == 0 && (t.hole(ax + 1, ay) || t.hole(ax, ay + 1) || t.hole(ax + 1, ay + 1)));
      if (centreHole) {
        out.holes[o] = 1;
        out.distance.values[o] = static_cast<float>(kInf);
        continue;
      }
      double lo = kInf;
      glm::dvec3 box(0.0);
      int covered = 0;
      bool step = false;  // between two neighbouring covered texels (+∞ beside finite is one)
      auto steps = [&](int x0, int y0, int x1, int y1) {
        if (x1 >= bx + factor || y1 >= by + factor || t.hole(x0, y0) || t.hole(x1, y1)) return false;
        const double a = eye.distance.at(x0, y0), b = eye.distance.at(x1, y1);
        return std::max(a, b) > std::min(a, b) * (1.0 + kSilhouetteStep);
      };
      for (int y = by; y < by + factor; ++y)
        for (int x = bx; x < bx + factor; ++x) {
          step = step || steps(x, y, x + 1, y) || steps(x, y, x, y + 1);
          if (t.hole(x, y)) continue;
          lo = std::min(lo, static_cast<double>(eye.distance.at(x, y)));
          box += glm::dvec3(color.at(x, y));
          ++covered;
        }
      glm::dvec3 c = box / static_cast<double>(covered);
      if (!step && covered == factor * factor) {
        glm::dvec3 centre;
        if (factor % 2) c = glm::dvec3(color.at(ax, ay));
        else if (catmullRomCentre(t, ax, ay, centre)) c = centre;
      }
      out.color.set(ox, oy, glm::vec3(c));
      out.distance.values[o] = static_cast<float>(lo);
    }
  if (holeFill && std::find(out.holes.begin(), out.holes.end(), 1) != out.holes.end()) fillHoles(out.color, out.holes, out.distance, from);
  return out;
}

}  // namespace sosvr
