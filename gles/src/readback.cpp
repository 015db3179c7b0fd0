#include "sosvr/gles/readback.hpp"

#include <cstdint>
#include <vector>

#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr::gles {

ColorImage readSrgb8Color(const Framebuffer& framebuffer, int width, int height) {
  return readSrgb8Color(&framebuffer, width, height, RowOrder::TopDown);
}

ColorImage readSrgb8Color(const Framebuffer* framebuffer, int width, int height, RowOrder rows) {
  std::vector<std::uint8_t> rgba(static_cast<size_t>(width) * height * 4);
  if (framebuffer) framebuffer->bind();
  else glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // glReadPixels gives GL's row 0 first: the image's bottom row where the rows are stored bottom-up.
  ColorImage out(width, height);
  for (int y = 0; y < height; ++y) {
    const size_t from = static_cast<size_t>(rows == RowOrder::BottomUp ? height - 1 - y : y) * width;
    for (size_t x = 0; x < static_cast<size_t>(width); ++x)
      for (size_t c = 0; c < 3; ++c) out.rgb[(static_cast<size_t>(y) * width + x) * 3 + c] = srgb8ToLinear(rgba[(from + x) * 4 + c]);
  }
  return out;
}

}  // namespace sosvr::gles
