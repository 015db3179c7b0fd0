// Depth edges for the edge-density split: where they are marked (both sides of a jump, the azimuth seam, finite next
// to infinite, not on smooth surfaces), grown by one sample, and the splat samples they give visited exactly once.
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "sosvr/core/render/depth_edges.hpp"
#include "test_numbers.hpp"

namespace sosvr {
namespace {

using test::kFloatInf;

DepthImage filled(int w, int h, float d) {
  DepthImage image(w, h);
  for (float& v : image.values) v = d;
  return image;
}

int marked(const DepthEdges& e) {
  int n = 0;
  for (auto f : e.flags) n += f;
  return n;
}

TEST(DepthEdges, SmoothSurfacesHaveNone) {
  DepthImage ramp(64, 32);
  // 0.5% per texel: a surface slanted well below the jump.
  for (int y = 0; y < ramp.height; ++y)
    for (int x = 0; x < ramp.width; ++x)
      ramp.values[static_cast<size_t>(y) * ramp.width + x] = 2.0f * std::pow(1.005f, static_cast<float>(y));
  // The seam joins columns 63 and 0, equal here.
  EXPECT_EQ(marked(depthEdges(ramp, 2)), 0);
  EXPECT_EQ(marked(depthEdges(filled(64, 32, kFloatInf), 4)), 0) << "all infinite: nothing to splat, no edge";
}

TEST(DepthEdges, AJumpMarksBothSidesGrownByOneSample) {
  DepthImage step = filled(64, 32, 2.0f);
  for (int y = 0; y < 32; ++y)
    for (int x = 20; x < 64; ++x) step.values[static_cast<size_t>(y) * 64 + x] = 2.1f;  // 5% farther from column 20 on
  const DepthEdges e = depthEdges(step, 2);
  ASSERT_EQ(e.width, 32);
  ASSERT_EQ(e.height, 16);
  // Texels 19 | 20 meet in samples 9 and 10; grown: 8 to 11. The seam (63 | 0) is a jump too: samples 31 and 0,
  // grown: 30, 31, 0, 1.
  const std::set<int> expected = {8, 9, 10, 11, 30, 31, 0, 1};
  for (int i = 0; i < e.height; ++i)
    for (int j = 0; j < e.width; ++j) EXPECT_EQ(e.at(j, i), expected.count(j) == 1) << j << ", " << i;
  EXPECT_TRUE(e.tileHasEdge(0, 0));
}

TEST(DepthEdges, FiniteNextToInfiniteIsAnEdgeAndTheJumpIsRelative) {
  DepthImage d = filled(64, 64, kFloatInf);
  d.values[static_cast<size_t>(41) * 64 + 9] = 100.0f;  // one finite texel in the sky, its neighbours in sample (2, 10) too
  const DepthEdges e = depthEdges(d, 4);
  EXPECT_TRUE(e.at(2, 10));
  EXPECT_EQ(marked(e), 9) << "its sample and the eight around it";
  DepthImage far = filled(64, 32, 1000.0f);
  far.values[5] = 1009.0f;  // 0.9%: below the jump at any distance
  EXPECT_EQ(marked(depthEdges(far, 2)), 0);
  far.values[5] = 1011.0f;
  EXPECT_GT(marked(depthEdges(far, 2)), 0);
}

TEST(DepthEdges, SplatSamplesCoverEachTexelOnceAtTheirDensity) {
  DepthImage d = filled(70, 36, 3.0f);  // sizes not divisible by the factor
  for (int y = 10; y < 20; ++y)
    for (int x = 30; x < 40; ++x) d.values[static_cast<size_t>(y) * 70 + x] = 1.0f;  // a near square
  for (const int factor : {2, 4}) {
    const DepthEdges edges = depthEdges(d, factor);
    std::set<std::pair<int, int>> fine;
    int coarse = 0;
    forEachSplatSample(d, factor, EdgeDensity::Full, [&](int x, int y, int f) {
      ASSERT_TRUE(x >= 0 && y >= 0 && x < d.width && y < d.height);
      if (f == 1) {
        EXPECT_TRUE(edges.at(x / factor, y / factor));
        EXPECT_TRUE(fine.insert({x, y}).second) << "each edge texel once";
      } else {
        EXPECT_EQ(f, factor);
        EXPECT_FALSE(edges.at(std::min(x / factor, edges.width - 1), std::min(y / factor, edges.height - 1)));
        ++coarse;
      }
    });
    const int edgeSamples = marked(edges);
    EXPECT_EQ(coarse, edges.width * edges.height - edgeSamples) << factor;
    EXPECT_GT(edgeSamples, 0);
    int downsampled = 0;
    forEachSplatSample(d, factor, EdgeDensity::Downsampled, [&](int, int, int f) {
      EXPECT_EQ(f, factor);
      ++downsampled;
    });
    EXPECT_EQ(downsampled, edges.width * edges.height);
  }
}

}  // namespace
}  // namespace sosvr
