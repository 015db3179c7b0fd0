// The sRGB transfer: the 8-bit encoder's table search gives exactly round(linearToSrgb(v) · 255), the pow it replaces.
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {
namespace {

std::uint8_t byPow(float v) {
  if (!(v > 0.0f)) return 0;
  return static_cast<std::uint8_t>(std::lround(std::clamp(linearToSrgb(std::min(v, 1.0f)), 0.0f, 1.0f) * 255.0f));
}

TEST(Srgb, EightBitEncodingEqualsThePowEverywhere) {
  // Every 61st float in [0, 1] (17 million values, all exponents), then both sides of every code step.
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  for (std::uint32_t bits = 0; bits <= one; bits += 61) {
    const float v = std::bit_cast<float>(bits);
    ASSERT_EQ(linearToSrgb8(v), byPow(v)) << v;
  }
  for (int code = 1; code < 256; ++code) {
    const float step = srgb8ToLinear(static_cast<std::uint8_t>(code)) - 0.5f * (srgb8ToLinear(static_cast<std::uint8_t>(code)) -
                                                                               srgb8ToLinear(static_cast<std::uint8_t>(code - 1)));
    float v = step;
    for (int ulp = 0; ulp < 2000; ++ulp) v = std::nextafter(v, 0.0f);
    for (int ulp = 0; ulp < 4000; ++ulp, v = std::nextafter(v, 2.0f)) ASSERT_EQ(linearToSrgb8(v), byPow(v)) << v << " near code " << code;
  }
  EXPECT_EQ(linearToSrgb8(0.0f), 0);
  EXPECT_EQ(linearToSrgb8(-1.0f), 0);
  EXPECT_EQ(linearToSrgb8(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(linearToSrgb8(1.0f), 255);
  EXPECT_EQ(linearToSrgb8(7.0f), 255);
  EXPECT_EQ(linearToSrgb8(std::numeric_limits<float>::infinity()), 255);
  for (int code = 0; code < 256; ++code) EXPECT_EQ(linearToSrgb8(srgb8ToLinear(static_cast<std::uint8_t>(code))), code);
}

}  // namespace
}  // namespace sosvr
