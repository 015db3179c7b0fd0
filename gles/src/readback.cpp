#include "sosvr/gles/readback.hpp"

#include <cstdint>
#include <vector>

#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr::gles {

ColorImage readSrgb8Color(const Framebuffer& framebuffer, int width, int height) {
  std::vector<std::uint8_t> rgba(static_cast<size_t>(width) * height * 4);
  framebuffer.bind();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  ColorImage out(width, height);
  for (size_t i = 0; i < rgba.size() / 4; ++i)
    for (size_t c = 0; c < 3; ++c) out.rgb[i * 3 + c] = srgb8ToLinear(rgba[i * 4 + c]);
  return out;
}

}  // namespace sosvr::gles
