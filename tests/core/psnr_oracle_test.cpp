// sosvr's PSNR (sums the squared differences itself, so that a program without OpenImageIO can measure) against
// OpenImageIO's ImageBufAlgo::compare, an independent implementation, on textured images: seeded noise, a smooth
// gradient against a shifted copy of itself, and with a mask, whose pixels count for neither image. Within 1e-6 dB:
// OpenImageIO squares each difference in single precision (at most 6e-8 relative per term, so at most 2.6e-7 dB) and
// sosvr in double; measured 1.4e-9 dB. A wrong mean (over 4 channels, or all pixels with a mask) is off by 1.2 dB and more.
#include <algorithm>
#include <cmath>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include "core/test_random.hpp"
#include "sosvr/core/data/image.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/core/metrics/metrics.hpp"

namespace sosvr {
namespace {

constexpr double kOracleToleranceDb = 1e-6;

// What sosvr's PSNR compares: display values (sRGB-encoded, clamped to [0, 1]).
OIIO::ImageBuf displayBuffer(const ColorImage& image, std::vector<float>& storage) {
  storage.resize(image.rgb.size());
  for (size_t i = 0; i < storage.size(); ++i) storage[i] = linearToSrgb(std::clamp(image.rgb[i], 0.0f, 1.0f));
  return OIIO::ImageBuf(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT), storage.data());
}

double oiioPsnr(const ColorImage& a, const ColorImage& b) {
  std::vector<float> sa, sb;
  const auto result = OIIO::ImageBufAlgo::compare(displayBuffer(a, sa), displayBuffer(b, sb), 1.0f, 1.0f);
  return 20.0 * std::log10(1.0 / result.rms_error);
}

ColorImage noise(int w, int h, std::uint64_t seed) {
  test::Random rng(seed);
  ColorImage out(w, h);
  for (float& v : out.rgb) v = static_cast<float>(rng.uniform(-0.1, 1.1));  // some outside [0, 1]: the clamp is tested too
  return out;
}

ColorImage gradient(int w, int h, double shift) {
  ColorImage out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        out.rgb[(static_cast<size_t>(y) * w + x) * 3 + c] =
            static_cast<float>(0.5 + 0.45 * std::sin(0.07 * (x + shift) + 0.05 * y + c));
  return out;
}

TEST(PsnrOracle, MatchesOpenImageIOsCompareOnTexturedImages) {
  const ColorImage a = noise(97, 61, 1), b = noise(97, 61, 2);
  EXPECT_NEAR(psnr(a, b), oiioPsnr(a, b), kOracleToleranceDb);
  const ColorImage g = gradient(320, 180, 0.0), shifted = gradient(320, 180, 0.6);
  EXPECT_NEAR(psnr(g, shifted), oiioPsnr(g, shifted), kOracleToleranceDb);
  EXPECT_GT(psnr(g, shifted), 20.0);  // a near copy: the sum is small, where summation order matters most
  EXPECT_TRUE(std::isinf(psnr(g, g)));
}

TEST(PsnrOracle, AMaskLeavesItsPixelsOutOfBothImages) {
  const ColorImage a = gradient(64, 48, 0.0), b = gradient(64, 48, 2.0);
  std::vector<std::uint8_t> mask(64 * 48, 0);
  ColorImage keptA(32, 48), keptB(32, 48);  // the left half alone, as OpenImageIO sees it
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      if (x >= 32) {
        mask[static_cast<size_t>(y) * 64 + x] = 1;
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        keptA.rgb[(static_cast<size_t>(y) * 32 + x) * 3 + c] = a.rgb[(static_cast<size_t>(y) * 64 + x) * 3 + c];
        keptB.rgb[(static_cast<size_t>(y) * 32 + x) * 3 + c] = b.rgb[(static_cast<size_t>(y) * 64 + x) * 3 + c];
      }
    }
  EXPECT_NEAR(psnr(a, b, &mask), oiioPsnr(keptA, keptB), kOracleToleranceDb);
  std::fill(mask.begin(), mask.end(), 1);
  EXPECT_TRUE(std::isinf(psnr(a, b, &mask)));
}

}  // namespace
}  // namespace sosvr
