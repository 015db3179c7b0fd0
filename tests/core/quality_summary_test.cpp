// Summary statistics of evaluated viewpoints and the Pareto front of speed/accuracy runs.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"

namespace sosvr {
namespace {

TEST(QualitySummary, MeanMedianFifthPercentileAndHoles) {
  std::vector<ViewQuality> views;
  for (int i = 1; i <= 20; ++i) views.push_back({static_cast<double>(i), 0.5, i == 7 ? 0.01 : 0.0});
  const QualitySummary s = summarize(views);
  EXPECT_EQ(s.viewpoints, 20);
  EXPECT_DOUBLE_EQ(s.psnrMean, 10.5);
  EXPECT_DOUBLE_EQ(s.psnrMedian, 10.5);
  EXPECT_DOUBLE_EQ(s.psnrP5, 1.0);  // nearest rank: ceil(0.05 · 20) = 1st
  EXPECT_DOUBLE_EQ(s.ssimMean, 0.5);
  EXPECT_DOUBLE_EQ(s.holeFractionMean, 0.0005);
  EXPECT_DOUBLE_EQ(s.holeFractionMax, 0.01);
  views.push_back({INFINITY, 1.0, 0.0});  // a perfect view is capped, not infinite
  EXPECT_TRUE(std::isfinite(summarize(views).psnrMean));
}

TEST(ParetoFront, MarksRunsNoOtherRunBeats) {
  // (ms, dB): B dominates A; C is fastest; D is most accurate; E ties D on accuracy but is slower.
  const std::vector<TradeoffPoint> runs = {{100, 20}, {90, 22}, {10, 15}, {500, 30}, {600, 30}, {90, 22}};
  const std::vector<bool> front = paretoFront(runs);
  EXPECT_EQ(front, std::vector<bool>({false, true, true, true, false, true}));  // identical runs both stay
}

}  // namespace
}  // namespace sosvr

namespace sosvr {
namespace {

// Object boundaries: a depth step marks the pixels within 2 px of it on both sides; a smooth slope (under 5% between
// neighbours) marks nothing; sky beside geometry is a boundary.
TEST(DepthEdges, StepsAndSkyAreBoundariesAndSlopesAreNot) {
  DepthImage step(16, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 16; ++x) step.values[static_cast<size_t>(y) * 16 + x] = x < 8 ? 1.0f : 2.0f;
  const auto mask = depthEdgeMask(step);
  for (int x = 0; x < 16; ++x) EXPECT_EQ(mask[static_cast<size_t>(x)], x >= 5 && x <= 10 ? 1 : 0) << x;
  DepthImage slope(16, 4);
  for (size_t i = 0; i < slope.values.size(); ++i) slope.values[i] = 10.0f + 0.01f * static_cast<float>(i % 16);
  const auto none = depthEdgeMask(slope);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
  slope.values[3] = INFINITY;
  const auto sky = depthEdgeMask(slope);
  EXPECT_EQ(sky[3], 1);
  EXPECT_EQ(sky[16 * 3 + 3], 1);  // the finite pixel below the sky is on the boundary too, and row 3 is 2 px from it
  EXPECT_EQ(sky[16 * 3 + 8], 0);
}

TEST(QualitySummary, EdgeMeansSkipViewsWithoutBoundaries) {
  ViewQuality a, b;
  a.psnr = b.psnr = 30.0;
  a.ivpsnr = 40.0, b.ivpsnr = 44.0;
  a.edgePsnr = 20.0, b.edgePsnr = NAN;
  a.interiorPsnr = 35.0, b.interiorPsnr = 31.0;
  const QualitySummary s = summarize({a, b});
  EXPECT_DOUBLE_EQ(s.ivpsnrMean, 42.0);
  EXPECT_DOUBLE_EQ(s.edgePsnrMean, 20.0);
  EXPECT_DOUBLE_EQ(s.interiorPsnrMean, 33.0);
}

}  // namespace
}  // namespace sosvr
