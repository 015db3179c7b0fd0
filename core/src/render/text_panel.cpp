#include "sosvr/core/render/text_panel.hpp"

#include <algorithm>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "fonts.hpp"
#include "sosvr/core/error.hpp"
#include "srgb_canvas.hpp"

namespace sosvr {

ColorImage drawTextPanel(const std::vector<std::string>& lines, int width, int fontSize) {
  if (fontSize < 8 || width < 16) throw Error("a text panel needs a font of 8 pixels or more and a width of 16 or more");
  namespace A = OIIO::ImageBufAlgo;
  const int lineHeight = fontSize * 5 / 4, margin = fontSize / 2;
  const int height = 2 * margin + lineHeight * static_cast<int>(std::max<size_t>(lines.size(), 1));
  // Drawn in sRGB values (what the font rasterizer's coverage blends in), converted to linear at the end.
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  A::fill(image, {0.08f, 0.08f, 0.1f});
  const float white[] = {0.95f, 0.95f, 0.95f};
  for (size_t k = 0; k < lines.size(); ++k) {
    if (lines[k].empty()) continue;
    const int baseline = margin + lineHeight * static_cast<int>(k) + fontSize;
    if (!A::render_text(image, margin, baseline, lines[k], fontSize, kSansFont, {white, 3}))
      throw Error(std::string("text panel: cannot draw text with ") + kSansFont + " (" + image.geterror() + ")");
  }
  return linearFromSrgbCanvas(image, "text panel");
}

}  // namespace sosvr
