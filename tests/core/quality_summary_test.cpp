// Summary statistics of evaluated viewpoints and the Pareto front of speed/accuracy runs.
#include <cmath>

#include <gtest/gtest.h>

#include "sosvr/core/quality_summary.hpp"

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
