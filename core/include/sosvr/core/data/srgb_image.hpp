#pragma once
// Colour as 8-bit files and GL_SRGB8 textures store it: sRGB codes. A dataset read for upload keeps its files' codes
// as they are; the conversions to and from linear light are exact for every code.
#include <cstdint>
#include <vector>

#include "sosvr/core/data/image.hpp"

namespace sosvr {

/// 8-bit sRGB-encoded RGB, three codes per pixel, rows top to bottom.
struct SrgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> codes;
};

/// Each linear value to its nearest 8-bit sRGB code (linearToSrgb8).
SrgbImage encodeSrgb8(const ColorImage& linear);
/// Each code to its linear value (srgb8ToLinear): encodeSrgb8(decodeSrgb8(x)) gives x back.
ColorImage decodeSrgb8(const SrgbImage& image);

}  // namespace sosvr
