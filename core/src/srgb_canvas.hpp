#pragma once
// Text and boxes are drawn in sRGB values (what the font rasterizer's coverage blends in); the images sosvr hands on
// are linear. Shared by the rating screen and the text panels.
#include <string>

#include <OpenImageIO/imagebuf.h>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {

/// The first three channels of an sRGB-valued float canvas as a linear image; throws sosvr::Error naming `what`.
inline ColorImage linearFromSrgbCanvas(const OIIO::ImageBuf& canvas, const std::string& what) {
  const int width = canvas.spec().width, height = canvas.spec().height;
  ColorImage out(width, height);
  if (!canvas.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, out.rgb.data()))
    throw Error(what + ": " + canvas.geterror());
  for (float& v : out.rgb) v = srgbToLinear(v);
  return out;
}

}  // namespace sosvr
