// Timings in fixed memory: percentiles within half a bin of the exact nearest-rank ones.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sosvr/core/metrics/duration_histogram.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"

namespace sosvr {
namespace {

TEST(DurationHistogram, PercentilesAreWithinAQuarterPercentOfTheExactOnes) {
  std::mt19937 random(5);
  std::lognormal_distribution<double> ms(std::log(11.0), 0.6);  // frame times around 11 ms, a long tail
  DurationHistogram histogram;
  std::vector<double> values;
  for (int i = 0; i < 20001; ++i) {
    values.push_back(ms(random));
    histogram.add(values.back());
  }
  EXPECT_EQ(histogram.count(), 20001);
  for (const double fraction : {0.01, 0.25, 0.5, 0.9, 0.99, 0.999}) {
    const double exact = percentileNearestRank(values, fraction);
    EXPECT_NEAR(histogram.percentileMs(fraction), exact, 0.0025 * exact) << fraction;
  }
  EXPECT_EQ(histogram.percentileMs(1.0), percentileNearestRank(values, 1.0));  // the maximum, exactly
  EXPECT_EQ(histogram.minMs(), percentileNearestRank(values, 1e-9));
}

TEST(DurationHistogram, EmptyExtremeAndNonNumbers) {
  DurationHistogram h;
  EXPECT_TRUE(h.empty());
  EXPECT_EQ(h.percentileMs(0.5), 0.0);
  h.add(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(h.empty());
  h.add(-3.0);  // a clock step backwards: counted as the shortest duration, not lost
  h.add(0.0);
  h.add(1e12);  // beyond 2.8 hours: counted as that
  EXPECT_EQ(h.count(), 3);
  EXPECT_EQ(h.minMs(), 1e-6);
  EXPECT_EQ(h.maxMs(), 1e7);
  EXPECT_NEAR(h.percentileMs(0.5), 1e-6, 0.0025e-6);
  // A single value is every percentile, exactly.
  DurationHistogram one;
  one.add(16.7);
  for (const double fraction : {0.01, 0.5, 0.99}) EXPECT_EQ(one.percentileMs(fraction), 16.7) << fraction;
}

}  // namespace
}  // namespace sosvr
