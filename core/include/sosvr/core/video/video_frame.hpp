#pragma once
// One decoded frame of a video stream, as the codec hands it over: 8-bit Y'CbCr 4:2:0 planes (colour) or one plane
// of 16-bit words (depth: inverse_u16 codes; 10- and 12-bit streams scaled to 16 bits). No colour conversion here.
// A sequence of image files hands over its colour as RGBA codes in the same type.
#include <array>
#include <cstdint>
#include <vector>

#include "sosvr/core/video/yuv_conversion.hpp"

namespace sosvr {

enum class VideoPixels {
  Yuv420p8,  ///< colour: Y' W×H, Cb and Cr ⌈W/2⌉×⌈H/2⌉, 8 bits each
  Gray16,    ///< depth: one W×H plane of 16-bit codes
  Rgba8,     ///< colour from image files: sRGB codes, 4 per pixel, in planes[0] (alpha 255)
};

struct VideoFrame {
  int width = 0, height = 0;
  VideoPixels pixels = VideoPixels::Yuv420p8;
  YuvColour colour;                                 ///< how the Y'CbCr codes map to R'G'B' (colour only)
  std::array<std::vector<std::uint8_t>, 3> planes;  ///< Y', Cb, Cr (Rgba8: planes[0] alone), rows packed (no padding)
  std::vector<std::uint16_t> gray;                  ///< depth codes, rows packed
  std::int64_t index = 0;                           ///< the frame's number in its stream, from 0

  int chromaWidth() const { return (width + 1) / 2; }
  int chromaHeight() const { return (height + 1) / 2; }
  /// Bytes of pixel data held.
  std::size_t bytes() const { return planes[0].size() + planes[1].size() + planes[2].size() + gray.size() * 2; }
};

/// Depth codes between 16 bits and a stream's `bits` (10, 12 or 16), rounded; 0 stays 0 (infinity).
inline std::uint16_t depthCodeToBits(std::uint16_t code16, int bits) {
  const std::uint32_t top = (1u << bits) - 1u;
  return static_cast<std::uint16_t>((code16 * top + 32767u) / 65535u);
}
inline std::uint16_t depthCodeFromBits(std::uint16_t code, int bits) {
  const std::uint32_t top = (1u << bits) - 1u;
  const std::uint32_t clamped = code > top ? top : code;
  return static_cast<std::uint16_t>((clamped * 65535u + top / 2u) / top);
}

}  // namespace sosvr
