#pragma once
// In-memory images of the core library: linear-light RGB colour and per-pixel distance, both float32, row 0 at the top.
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace sosvr {

/// Linear-light RGB, three floats per pixel, rows top to bottom.
struct ColorImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;

  ColorImage() = default;
  ColorImage(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0.0f) {}
  glm::vec3 at(int x, int y) const {
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  void set(int x, int y, const glm::vec3& c) {
    const size_t i = (static_cast<size_t>(y) * width + x) * 3;
    rgb[i] = c.r;
    rgb[i + 1] = c.g;
    rgb[i + 2] = c.b;
  }
};

/// One float per pixel: a distance in meters (along the ray for a panorama, from the eye for an eye view); +∞ allowed.
struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> values;

  DepthImage() = default;
  DepthImage(int w, int h) : width(w), height(h), values(static_cast<size_t>(w) * h, 0.0f) {}
  float at(int x, int y) const { return values[static_cast<size_t>(y) * width + x]; }
  void set(int x, int y, float d) { values[static_cast<size_t>(y) * width + x] = d; }
};

}  // namespace sosvr
