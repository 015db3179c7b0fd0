// How analyze combines a sequence's frames: the worst frame decides a setting's loss, times average, and the cheapest
// setting within the loss is picked on that (no GL: the measurements are given).
#include <gtest/gtest.h>

#include "sosvr/gles/knob_measurement.hpp"

namespace sosvr::gles {
namespace {

MeasuredKnobPoint point(const char* name, double ms, double psnr) { return {KnobPoint{name, {}, {}}, ms, psnr}; }

TEST(WorstOverFrames, TheWorstFrameDecidesEachLossAndTimesAverage) {
  // Frame 0: A loses 0.1 dB, B 1.0. Frame 1: A loses 0.8, B 0.1. Worst: A 0.8, B 1.0.
  const std::vector<std::vector<MeasuredKnobPoint>> frames = {
      {point("default", 10, 30.0), point("A", 5, 29.9), point("B", 3, 29.0)},
      {point("default", 12, 28.0), point("A", 7, 27.2), point("B", 3, 27.9)},
  };
  const std::vector<MeasuredKnobPoint> combined = worstOverFrames(frames);
  ASSERT_EQ(combined.size(), 3u);
  EXPECT_DOUBLE_EQ(combined[0].frameMs, 11.0);
  EXPECT_DOUBLE_EQ(combined[1].frameMs, 6.0);
  EXPECT_NEAR(combined[0].psnr - combined[1].psnr, 0.8, 1e-12);
  EXPECT_NEAR(combined[0].psnr - combined[2].psnr, 1.0, 1e-12);
  EXPECT_NEAR(combined[0].psnr, 29.0, 1e-12);  // the default's mean: its own loss is 0 in every frame
  EXPECT_EQ(cheapestWithin(combined, 0.9).point.name, "A");  // B loses 1.0 in frame 0, though only 0.1 in frame 1
  EXPECT_EQ(cheapestWithin(combined, 1.0 + 1e-9).point.name, "B");
  EXPECT_EQ(cheapestWithin(combined, 0.5).point.name, "default");
}

TEST(WorstOverFrames, OneFrameIsThatFramesMeasurement) {
  const std::vector<std::vector<MeasuredKnobPoint>> one = {{point("default", 10, 30.0), point("A", 5, 29.5)}};
  const std::vector<MeasuredKnobPoint> combined = worstOverFrames(one);
  EXPECT_DOUBLE_EQ(combined[1].psnr, 29.5);
  EXPECT_DOUBLE_EQ(combined[1].frameMs, 5.0);
}

}  // namespace
}  // namespace sosvr::gles
