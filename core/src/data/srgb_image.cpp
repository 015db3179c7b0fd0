#include "sosvr/core/data/srgb_image.hpp"

#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {

SrgbImage encodeSrgb8(const ColorImage& linear) {
  SrgbImage out;
  out.width = linear.width;
  out.height = linear.height;
  out.codes.resize(linear.rgb.size());
  for (size_t i = 0; i < out.codes.size(); ++i) out.codes[i] = linearToSrgb8(linear.rgb[i]);
  return out;
}

ColorImage decodeSrgb8(const SrgbImage& image) {
  ColorImage out;
  out.width = image.width;
  out.height = image.height;
  out.rgb.resize(image.codes.size());
  for (size_t i = 0; i < out.rgb.size(); ++i) out.rgb[i] = srgb8ToLinear(image.codes[i]);
  return out;
}

}  // namespace sosvr
