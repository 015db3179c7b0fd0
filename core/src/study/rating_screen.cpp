#include "sosvr/core/study/rating_screen.hpp"

#include <cstdio>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "fonts.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/study/rating_prompt.hpp"
#include "srgb_canvas.hpp"

namespace sosvr {

namespace {
int textUnit(int height) { return height / 18; }  // text sizes and spacing scale with the panel
}  // namespace

RatingBox ratingBox(int rating, int width, int height) {
  const int margin = width / 24, gap = width / 96;
  const int cell = (width - 2 * margin - 6 * gap) / 7;
  const int x0 = margin + (rating - kLowestRating) * (cell + gap);
  return {x0, textUnit(height) * 8, x0 + cell, textUnit(height) * 14};
}

ColorImage drawRatingScreen(const RatingScreenText& text, int selected, int width, int height) {
  if (width < 320 || height < 180) throw Error("the rating screen needs at least 320x180 pixels");
  ccrLabel(selected);  // checks the range
  namespace A = OIIO::ImageBufAlgo;
  // Drawn in sRGB values (what the font rasterizer's coverage blends in), converted to linear at the end.
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  A::fill(image, {0.12f, 0.12f, 0.14f});
  const float white[] = {0.95f, 0.95f, 0.95f}, grey[] = {0.6f, 0.6f, 0.62f}, dark[] = {0.1f, 0.1f, 0.12f};
  const float highlight[] = {0.25f, 0.6f, 0.95f}, box[] = {0.22f, 0.22f, 0.26f};
  const int unit = textUnit(height);
  auto say = [&](int x, int y, const std::string& words, int size, const float* colour) {
    if (words.empty()) return;
    if (!A::render_text(image, x, y, words, size, kSansFont, {colour, 3}, A::TextAlignX::Center))
      throw Error(std::string("rating screen: cannot draw text with ") + kSansFont + " (" + image.geterror() + ")");
  };
  say(width / 2, unit * 3, text.heading, unit * 3 / 4, grey);
  say(width / 2, unit * 6, text.question, unit, white);  // 50 characters of about 0.55 em: 86% of the width
  for (int r = kLowestRating; r <= kHighestRating; ++r) {
    const auto [x0, top, x1, bottom] = ratingBox(r, width, height);
    const int cell = x1 - x0;
    const bool on = r == selected;
    A::render_box(image, x0, top, x1, bottom, on ? highlight : box, true);
    char number[8];
    std::snprintf(number, sizeof number, "%+d", r);
    if (r == 0) number[0] = '0', number[1] = 0;
    say(x0 + cell / 2, top + unit * 3, number, unit * 2, on ? dark : white);
    // Two-word labels wrap: "Slightly" over "better".
    const std::string label(ccrLabel(r));
    const size_t space = label.find(' ');
    const int size = std::max(8, std::min(unit, cell / 6));
    if (space == std::string::npos) {
      say(x0 + cell / 2, top + unit * 5, label, size, on ? dark : grey);
    } else {
      say(x0 + cell / 2, top + unit * 9 / 2, label.substr(0, space), size, on ? dark : grey);
      say(x0 + cell / 2, top + unit * 11 / 2, label.substr(space + 1), size, on ? dark : grey);
    }
  }
  say(width / 2, unit * 16, text.hint, unit * 3 / 4, grey);
  return linearFromSrgbCanvas(image, "rating screen");
}

}  // namespace sosvr
