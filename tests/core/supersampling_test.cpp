// The supersampled eye's reduction to the output (the CPU twin of resolve_supersampled.frag).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/render/knob_table.hpp"
#include "sosvr/core/render/supersampling.hpp"
#include "test_numbers.hpp"

namespace sosvr {
namespace {

using test::kFloatInf;

ColorImage ramp(int w, int h) {
  ColorImage c(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) c.set(x, y, glm::vec3(0.01f * x, 0.02f * y, 0.5f));
  return c;
}

DepthImage flat(int w, int h, float d) {
  DepthImage out(w, h);
  std::fill(out.values.begin(), out.values.end(), d);
  return out;
}

// A supersampled eye without holes.
RenderedEye covered(const ColorImage& color, const DepthImage& distance) {
  return {color, distance, std::vector<std::uint8_t>(color.rgb.size() / 3, 0), 0.0};
}

ColorImage reduce(const ColorImage& color, const DepthImage& distance, int factor) {
  return reduceSupersampled(covered(color, distance), factor, true).color;
}

TEST(Supersampling, FactorIsTheEyeScaleAboveOne) {
  RenderSettings s;
  EXPECT_EQ(supersamplingFactor(s), 1);
  s.eyeScale = 0.5;
  EXPECT_EQ(supersamplingFactor(s), 1);
  s.eyeScale = 3.0;
  EXPECT_EQ(supersamplingFactor(s), 3);
  // Above 1 only whole factors: a fractional one would put no rendered sample at a pixel's centre or footprint edge.
  for (const char* ok : {"2", "3", "4", "0.5", "1"}) EXPECT_TRUE(knobAccepts(knobNamed("eye_scale"), ok)) << ok;
  for (const char* bad : {"1.5", "2.5", "5", "0"}) EXPECT_FALSE(knobAccepts(knobNamed("eye_scale"), bad)) << bad;
}

// Away from silhouettes an odd factor keeps the centre texel and an even one interpolates the centre: on a linear
// ramp both give the ramp's value at the output pixel's centre (Catmull-Rom reproduces linear functions exactly).
TEST(Supersampling, SmoothSurfacesKeepTheirCentre) {
  for (const int factor : {2, 3, 4}) {
    const int w = 6 * factor, h = 4 * factor;
    const ColorImage big = ramp(w, h);
    const ColorImage out = reduce(big, flat(w, h, 2.0f), factor);
    ASSERT_EQ(out.width, 6);
    ASSERT_EQ(out.height, 4);
    for (int oy = 1; oy + 1 < out.height; ++oy)  // the border rows clamp their Catmull-Rom taps
      for (int ox = 1; ox + 1 < out.width; ++ox) {
        const double cx = (ox + 0.5) * factor - 0.5, cy = (oy + 0.5) * factor - 0.5;  // centre, in big texels
        EXPECT_NEAR(out.at(ox, oy).r, 0.01 * cx, 1e-6) << factor;
        EXPECT_NEAR(out.at(ox, oy).g, 0.02 * cy, 1e-6) << factor;
      }
  }
}

// Where two neighbouring distances under a pixel differ by more than kSilhouetteStep, the pixel is the mean of its footprint: a
// silhouette covering 3 of 9 texels gives a third of the foreground's colour.
TEST(Supersampling, SilhouettesBlendByCoverage) {
  ColorImage big(3, 3);
  DepthImage distance = flat(3, 3, 10.0f);
  for (int y = 0; y < 3; ++y) {
    big.set(0, y, glm::vec3(0.9f));
    distance.values[static_cast<size_t>(y) * 3] = 1.0f;
  }
  EXPECT_NEAR(reduce(big, distance, 3).at(0, 0).r, 0.3, 1e-6);
  // Geometry beside the far field is a silhouette too; far field alone is not (it keeps the centre).
  distance = flat(3, 3, kFloatInf);
  distance.values[0] = 1.0f;
  EXPECT_NEAR(reduce(big, distance, 3).at(0, 0).r, 0.3, 1e-6);
  EXPECT_NEAR(reduce(big, flat(3, 3, kFloatInf), 3).at(0, 0).r, 0.0, 1e-9);
  // A smaller step is one surface: the centre.
  distance = flat(3, 3, 10.0f);
  distance.values[0] = 10.4f;
  EXPECT_NEAR(reduce(big, distance, 3).at(0, 0).r, 0.0, 1e-9);
  // A surface at a grazing angle, as the splat leaves it: each texel 20% further than its neighbour (a 2.1x spread
  // across the pixel), but no step of a silhouette: the centre.
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) distance.values[static_cast<size_t>(y) * 3 + x] = 10.0f * std::pow(1.2f, static_cast<float>(x + y));
  EXPECT_NEAR(reduce(big, distance, 3).at(0, 0).r, 0.0, 1e-9);
}

TEST(Supersampling, NeverUndershootsBlackAndRefusesPartialPixels) {
  ColorImage step(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 4; x < 8; ++x) step.set(x, y, glm::vec3(1.0f));
  const ColorImage out = reduce(step, flat(8, 8, 3.0f), 2);
  for (const float v : out.rgb) EXPECT_GE(v, 0.0f);
  EXPECT_GT(out.at(2, 1).r, 1.0f);  // the overshoot on the bright side stays: it is what the centre interpolates
  EXPECT_THROW(reduce(step, flat(8, 8, 3.0f), 3), Error);
  EXPECT_THROW(reduce(step, flat(8, 6, 3.0f), 2), Error);
  RenderedEye short_ = covered(step, flat(8, 8, 3.0f));
  short_.holes.pop_back();
  EXPECT_THROW(reduceSupersampled(short_, 2, true), Error);
}

// Holes are filled at the output size, as an unscaled eye's: a pixel whose centre is a hole stays one (and is filled
// by push-pull there), one with holes beside a covered centre averages its covered texels, and the unfilled holes
// never enter a pixel's colour.
TEST(Supersampling, HolesAreFilledAtTheOutputSize) {
  for (const int factor : {3, 4}) {  // (at 2 every texel is one of the centre's four)
    const int n = 4;  // output pixels per axis
    ColorImage big(n * factor, n * factor);
    for (float& v : big.rgb) v = 0.25f;
    RenderedEye eye = covered(big, flat(n * factor, n * factor, 2.0f));
    auto setHole = [&](int x, int y) {
      eye.holes[static_cast<size_t>(y) * eye.color.width + x] = 1;
      eye.color.set(x, y, glm::vec3(100.0f));  // an unfilled hole's colour must not leak
      eye.distance.values[static_cast<size_t>(y) * eye.color.width + x] = kFloatInf;
    };
    // Output pixel (1, 1): every texel a hole. Output pixel (2, 2): one corner texel a hole, the centre covered.
    for (int y = factor; y < 2 * factor; ++y)
      for (int x = factor; x < 2 * factor; ++x) setHole(x, y);
    setHole(2 * factor, 2 * factor);
    const RenderedEye unfilled = reduceSupersampled(eye, factor, false);
    ASSERT_EQ(unfilled.color.width, n);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) EXPECT_EQ(unfilled.holes[static_cast<size_t>(y) * n + x], x == 1 && y == 1 ? 1 : 0) << factor;
    EXPECT_NEAR(unfilled.color.at(2, 2).r, 0.25, 1e-6) << factor;
    EXPECT_EQ(unfilled.distance.at(2, 2), 2.0f);
    const RenderedEye filled = reduceSupersampled(eye, factor, true);
    EXPECT_NEAR(filled.color.at(1, 1).r, 0.25, 1e-6) << factor;  // filled from its neighbours, all 0.25
    for (float v : filled.color.rgb) EXPECT_LT(v, 1.0f) << factor;
  }
}

}  // namespace
}  // namespace sosvr
