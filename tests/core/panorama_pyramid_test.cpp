#include <gtest/gtest.h>

#include "sosvr/core/geometry/panorama_pyramid.hpp"

namespace sosvr {
namespace {

TEST(PanoramaPyramid, LevelSizesFollowGles) {
  EXPECT_EQ(levelCount(4096, 2048), 13);  // 4096 … 1
  EXPECT_EQ(levelCount(1, 1), 1);
  EXPECT_EQ(levelCount(5, 3), 3);  // 5x3, 2x1, 1x1
  ColorImage base(5, 3);
  const std::vector<ColorImage> levels = coarserLevels(base);
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[0].width, 2);
  EXPECT_EQ(levels[0].height, 1);
  EXPECT_EQ(levels[1].width, 1);
  EXPECT_EQ(levels[1].height, 1);
}

// A one-texel checker of black and white is mid grey in linear light at every coarser level: the footprint lookup
// reads the scene's mean radiance there, not an alias of the pattern and not the darker mean of sRGB codes.
TEST(PanoramaPyramid, EachLevelIsTheLinearMeanOfTheTexelsUnderIt) {
  ColorImage checker(64, 32);
  for (int y = 0; y < checker.height; ++y)
    for (int x = 0; x < checker.width; ++x) checker.set(x, y, glm::vec3((x + y) % 2 == 0 ? 1.0f : 0.0f, 0.25f, 0.0f));
  const std::vector<ColorImage> levels = coarserLevels(checker);
  ASSERT_EQ(levels.size(), 6u);  // 32x16 … 1x1
  for (const ColorImage& level : levels)
    for (int y = 0; y < level.height; ++y)
      for (int x = 0; x < level.width; ++x) {
        EXPECT_FLOAT_EQ(level.at(x, y).r, 0.5f);
        EXPECT_FLOAT_EQ(level.at(x, y).g, 0.25f);
      }
  // A ramp: each texel of level 1 is the mean of its 2 x 2 block; the odd last column of a 5-wide image is dropped.
  ColorImage ramp(5, 2);
  for (int x = 0; x < 5; ++x) {
    ramp.set(x, 0, glm::vec3(static_cast<float>(x)));
    ramp.set(x, 1, glm::vec3(static_cast<float>(x + 10)));
  }
  const ColorImage half = coarserLevels(ramp)[0];
  ASSERT_EQ(half.width, 2);
  EXPECT_FLOAT_EQ(half.at(0, 0).r, (0 + 1 + 10 + 11) / 4.0f);
  EXPECT_FLOAT_EQ(half.at(1, 0).r, (2 + 3 + 12 + 13) / 4.0f);
}

}  // namespace
}  // namespace sosvr
