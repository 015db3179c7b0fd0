#pragma once
// The rating screen as an image, shown on a panel in the headset: the trial, the question, the seven grades with
// the selected one highlighted, and how to answer. Drawn on the CPU once per change of selection.
#include <string>

#include "sosvr/core/data/image.hpp"

namespace sosvr {

struct RatingScreenText {
  std::string heading;                 ///< e.g. "Trial 3 of 30"
  std::string question = "How was the second video compared with the first?";
  std::string hint = "Left / right to choose, Enter to confirm";
};

/// Where a grade's box lies on a width × height screen, in pixels ([x0, x1) × [y0, y1)): the drawing's layout, for
/// whatever has to find a box (a pointer's hit test, a test).
struct RatingBox {
  int x0, y0, x1, y1;
};
RatingBox ratingBox(int rating, int width, int height);

/// A width × height image (linear RGB), the grade `selected` (−3 … +3) highlighted. Throws sosvr::Error for a size
/// under 320 × 180 (the labels would not fit) or a selection outside the scale.
ColorImage drawRatingScreen(const RatingScreenText& text, int selected, int width, int height);

}  // namespace sosvr
