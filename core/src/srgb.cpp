#include "sosvr/core/srgb.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sosvr {

float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

float linearToSrgb(float v) { return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f; }

std::uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // NaN and negatives to black
  return static_cast<std::uint8_t>(std::lround(std::clamp(linearToSrgb(std::min(linear, 1.0f)), 0.0f, 1.0f) * 255.0f));
}

float srgb8ToLinear(std::uint8_t code) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[static_cast<size_t>(i)] = srgbToLinear(static_cast<float>(i) / 255.0f);
    return t;
  }();
  return table[code];
}

}  // namespace sosvr
