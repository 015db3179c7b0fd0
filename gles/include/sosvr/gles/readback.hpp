#pragma once
// Reading an sRGB8-coded colour attachment back as a linear image, top row first.
#include "sosvr/core/data/image.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/render_target.hpp"

namespace sosvr::gles {

/// glReadPixels of colour attachment 0 of `framebuffer` (bound on return), decoded from sRGB8 to linear; row 0 of the
/// framebuffer is row 0 of the image.
ColorImage readSrgb8Color(const Framebuffer& framebuffer, int width, int height);
/// The same for `framebuffer` or, with nullptr, the window's (whose stored values are the sRGB codes its pass wrote),
/// stored with its rows in `rows`: the image comes back upright either way.
ColorImage readSrgb8Color(const Framebuffer* framebuffer, int width, int height, RowOrder rows);

}  // namespace sosvr::gles
