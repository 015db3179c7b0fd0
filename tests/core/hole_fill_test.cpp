// Push-pull hole filling on the CPU (the twin of hole_push.frag, hole_pull.frag and hole_composite.frag): from all
// covered pixels weighted by distance, or from the background surface alone.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/render/hole_fill.hpp"
#include "test_numbers.hpp"

namespace sosvr {
namespace {

using test::kFloatInf;
const glm::vec3 kOccluder(0.9f, 0.1f, 0.1f), kBackground(0.1f, 0.2f, 0.8f);

// A disocclusion: an occluder at 1 m on the left, the background at `far` on the right, and between them a band of
// holes (what the occluder hid from the panoramas and the eye now sees).
struct Disocclusion {
  ColorImage color{64, 32};
  DepthImage distance{64, 32};
  std::vector<std::uint8_t> holes = std::vector<std::uint8_t>(64 * 32, 0);

  explicit Disocclusion(float far, int holeFrom = 27, int holeTo = 37) {
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 64; ++x) {
        const size_t i = static_cast<size_t>(y) * 64 + x;
        const bool front = x < holeFrom;
        color.set(x, y, front ? kOccluder : kBackground);
        distance.values[i] = front ? 1.0f : far;
        holes[i] = x >= holeFrom && x < holeTo;
      }
  }
};

// How much of the occluder's colour a hole pixel took: 0 for the background's, 1 for the occluder's (by red).
double occluderShare(const glm::vec3& c) { return (c.r - kBackground.r) / (kOccluder.r - kBackground.r); }

double meanOccluderShare(const Disocclusion& d) {
  double share = 0.0;
  for (int y = 0; y < 32; ++y)
    for (int x = 27; x < 37; ++x) share += occluderShare(d.color.at(x, y)) / (32 * 10);
  return share;
}

// The default source lets the occluder in whatever the depth ratio: its weights lean on the background (41 or 101
// against 2), but a pulled texel weighs 1e-3 against the real ones beside it, so the occluder's side of the pyramid
// wins near the occluder. The background source keeps it out entirely.
TEST(HoleFill, BackgroundFillsADisocclusionWithTheBackgroundAtAnyDepthRatio) {
  for (const float far : {1.5f, 3.0f, 40.0f, kFloatInf}) {
    Disocclusion background(far), all(far);
    fillHoles(background.color, background.holes, background.distance, HoleFillFrom::Background);
    fillHoles(all.color, all.holes, all.distance, HoleFillFrom::All);
    double worst = 0.0;
    for (int y = 0; y < 32; ++y)
      for (int x = 27; x < 37; ++x)
        worst = std::max(worst, static_cast<double>(glm::length(background.color.at(x, y) - kBackground)));
    EXPECT_LT(worst, 1e-6) << "background at " << far << " m";
    EXPECT_GT(meanOccluderShare(all), 0.1) << "background at " << far << " m";
  }
}

// A gap inside one surface (distance sloping by 0.5% a pixel, colour ramping) takes that surface's colour from both
// sides in either mode: the background source treats distances within 10% as one surface.
TEST(HoleFill, AGapInOneSurfaceTakesTheSurfaceAround) {
  for (const HoleFillFrom from : {HoleFillFrom::All, HoleFillFrom::Background}) {
    ColorImage color(32, 32);
    DepthImage distance(32, 32);
    std::vector<std::uint8_t> holes(32 * 32, 0);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        color.set(x, y, glm::vec3(0.2f + 0.01f * x, 0.5f, 0.3f));
        distance.values[static_cast<size_t>(y) * 32 + x] = 2.0f * (1.0f + 0.005f * x);
        holes[static_cast<size_t>(y) * 32 + x] = x >= 14 && x < 18 && y >= 14 && y < 18;
      }
    fillHoles(color, holes, distance, from);
    for (int y = 14; y < 18; ++y)
      for (int x = 14; x < 18; ++x) {
        const glm::vec3 c = color.at(x, y);
        EXPECT_NEAR(c.r, 0.2f + 0.01f * x, 0.03f) << holeFillFromName(from) << " at " << x << "," << y;
        EXPECT_FLOAT_EQ(c.g, 0.5f);
        EXPECT_FLOAT_EQ(c.b, 0.3f);
      }
  }
}

TEST(HoleFill, AnImageOfHolesStaysAsItIs) {
  for (const HoleFillFrom from : {HoleFillFrom::All, HoleFillFrom::Background}) {
    ColorImage color(5, 3);
    DepthImage distance(5, 3);
    const std::vector<std::uint8_t> holes(15, 1);
    fillHoles(color, holes, distance, from);
    for (const float v : color.rgb) EXPECT_EQ(v, 0.0f) << holeFillFromName(from);
  }
}

TEST(HoleFill, SourcesParseAndName) {
  EXPECT_EQ(parseHoleFillFrom("all"), HoleFillFrom::All);
  EXPECT_EQ(parseHoleFillFrom("background"), HoleFillFrom::Background);
  EXPECT_EQ(holeFillFromName(HoleFillFrom::Background), "background");
  EXPECT_THROW(parseHoleFillFrom("foreground"), Error);
}

}  // namespace
}  // namespace sosvr
