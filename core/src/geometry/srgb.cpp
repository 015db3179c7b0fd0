#include "sosvr/core/geometry/srgb.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>

namespace sosvr {

float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

float linearToSrgb(float v) { return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f; }

namespace {

std::uint8_t linearToSrgb8ByPow(float linear) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(linearToSrgb(std::min(linear, 1.0f)), 0.0f, 1.0f) * 255.0f));
}

// steps[k] is the smallest float whose code is k + 1; the code of v is the number of steps at or below it. Found by
// bisection on the float bit patterns (monotonic for v >= 0), so the search gives exactly what the pow gives.
const std::array<float, 255>& codeSteps() {
  static const std::array<float, 255> steps = [] {
    std::array<float, 255> t{};
    for (int k = 0; k < 255; ++k) {
      std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);  // code(lo) <= k < code(hi)
      while (hi - lo > 1) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        if (linearToSrgb8ByPow(std::bit_cast<float>(mid)) > k) hi = mid;
        else lo = mid;
      }
      t[static_cast<size_t>(k)] = std::bit_cast<float>(hi);
    }
    return t;
  }();
  return steps;
}

// A first guess of the code by sqrt(v) in 4096 buckets (code steps are at least 0.005 apart in sqrt(v), so a guess is
// within a step or two); the walk along the steps from there makes the result exact whatever the guess.
constexpr int kBuckets = 4096;
const std::array<std::uint8_t, kBuckets + 1>& codeGuesses() {
  static const std::array<std::uint8_t, kBuckets + 1> guesses = [] {
    std::array<std::uint8_t, kBuckets + 1> t{};
    const auto& steps = codeSteps();
    for (int i = 0; i <= kBuckets; ++i) {
      const float v = static_cast<float>(i) / kBuckets * static_cast<float>(i) / kBuckets;
      t[static_cast<size_t>(i)] = static_cast<std::uint8_t>(std::upper_bound(steps.begin(), steps.end(), v) - steps.begin());
    }
    return t;
  }();
  return guesses;
}

}  // namespace

std::uint8_t linearToSrgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // NaN and negatives to black
  if (linear >= 1.0f) return 255;
  const auto& steps = codeSteps();
  int code = codeGuesses()[static_cast<size_t>(std::sqrt(linear) * kBuckets)];
  while (code > 0 && linear < steps[static_cast<size_t>(code - 1)]) --code;
  while (code < 255 && linear >= steps[static_cast<size_t>(code)]) ++code;
  return static_cast<std::uint8_t>(code);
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
