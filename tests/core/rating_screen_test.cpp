// The rating screen: the CCR scale's words, the selection a subject moves, and the panel image that shows it.
#include <utility>

#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/study/rating_prompt.hpp"
#include "sosvr/core/study/rating_screen.hpp"

namespace sosvr {
namespace {

TEST(RatingPrompt, StartsAtTheSameMovesWithinTheScaleAndAnswersOnConfirm) {
  RatingPrompt prompt;
  EXPECT_EQ(prompt.selected(), 0);  // no grade suggested
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(prompt.apply(RatingInput::Higher));
  EXPECT_EQ(prompt.selected(), 3);  // stops at +3
  for (int k = 0; k < 9; ++k) prompt.apply(RatingInput::Lower);
  EXPECT_EQ(prompt.selected(), -3);
  prompt.apply(RatingInput::Higher);
  EXPECT_EQ(prompt.apply(RatingInput::Confirm), -2);
}

TEST(RatingPrompt, TheScaleHasThePapersSevenGrades) {
  EXPECT_EQ(ccrLabel(-3), "Much worse");
  EXPECT_EQ(ccrLabel(0), "The same");
  EXPECT_EQ(ccrLabel(3), "Much better");
  EXPECT_THROW(ccrLabel(4), Error);
}

// The mean colour of a box's top strip (above its number): the highlight is blue, the others grey.
glm::vec3 boxColour(const ColorImage& image, int rating) {
  const RatingBox box = ratingBox(rating, image.width, image.height);
  glm::vec3 sum(0.0f);
  for (int x = box.x0 + 2; x < box.x1 - 2; ++x) sum += image.at(x, box.y0 + 3);
  return sum / static_cast<float>(box.x1 - box.x0 - 4);
}

TEST(RatingScreen, BoxesAreInOrderWithoutOverlapInsideTheScreen) {
  for (const auto& [w, h] : {std::pair{320, 180}, std::pair{960, 540}, std::pair{1999, 1001}}) {
    for (int r = -3; r <= 3; ++r) {
      const RatingBox box = ratingBox(r, w, h);
      EXPECT_GT(box.x1 - box.x0, w / 10) << w << "x" << h << " grade " << r;
      EXPECT_GT(box.y1, box.y0);
      EXPECT_GE(box.x0, 0);
      EXPECT_LE(box.x1, w);
      EXPECT_LE(box.y1, h);
      if (r > -3) {
        EXPECT_GT(box.x0, ratingBox(r - 1, w, h).x1) << "a gap between neighbours";
      }
    }
  }
}

TEST(RatingScreen, HighlightsTheSelectedGradeOnly) {
  const ColorImage image = drawRatingScreen({"Trial 3 of 30"}, 2, 960, 540);
  ASSERT_EQ(image.width, 960);
  for (int r = -3; r <= 3; ++r) {
    const glm::vec3 c = boxColour(image, r);
    if (r == 2) EXPECT_GT(c.b, c.r + 0.3f) << "the selected box is blue";
    else EXPECT_NEAR(c.b, c.r, 0.02f) << r << ": an unselected box is grey";
  }
  // Text is drawn: the question's row has bright pixels, and another selection changes the image.
  float brightest = 0.0f;
  for (int x = 0; x < image.width; ++x) brightest = std::max(brightest, image.at(x, 540 / 18 * 6 - 8).g);
  EXPECT_GT(brightest, 0.5f);
  EXPECT_NE(drawRatingScreen({"Trial 3 of 30"}, 1, 960, 540).rgb, image.rgb);
}

TEST(RatingScreen, RefusesASizeTooSmallForItsLabels) {
  EXPECT_THROW(drawRatingScreen({}, 0, 200, 100), Error);
  EXPECT_THROW(drawRatingScreen({}, 5, 960, 540), Error);
}

}  // namespace
}  // namespace sosvr
