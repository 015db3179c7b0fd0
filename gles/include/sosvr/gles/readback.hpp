#pragma once
// Reading an sRGB8 colour attachment back as a linear image (row 0 of the framebuffer is row 0 of the image).
#include "sosvr/core/data/image.hpp"
#include "sosvr/gles/framebuffer.hpp"

namespace sosvr::gles {

/// glReadPixels of colour attachment 0 of `framebuffer` (bound on return), decoded from sRGB8 to linear.
ColorImage readSrgb8Color(const Framebuffer& framebuffer, int width, int height);

}  // namespace sosvr::gles
