#pragma once
// 8-bit planar Y'CbCr, as the field's view-synthesis metrics (IV-PSNR, WS-PSNR) read it: 4:4:4 planes of W×H. RGB
// images become BT.709 limited range from their 8-bit R'G'B' codes (no linearisation) with exact integer arithmetic
// rounded half up, as ../shared/data/metrics/README.md specifies; raw files are 4:4:4 or 4:2:0 (chroma repeated 2×2).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/data/image_io.hpp"

namespace sosvr {

struct YuvImage {
  int width = 0, height = 0;
  std::array<std::vector<std::uint8_t>, 3> planes;  ///< Y, Cb, Cr, row-major, W×H each
  std::uint8_t at(int plane, int x, int y) const { return planes[static_cast<size_t>(plane)][static_cast<size_t>(y) * width + x]; }
};

enum class YuvLayout { Yuv444p, Yuv420p };
/// "yuv444p" or "yuv420p"; throws sosvr::Error otherwise.
YuvLayout parseYuvLayout(const std::string& name);

/// BT.709 limited-range Y'CbCr of interleaved 8-bit R'G'B' codes (3 per pixel).
YuvImage yuvFromRgb8(std::span<const std::uint8_t> rgb, int width, int height);
/// The same from a decoded file: 8-bit codes as they are, 16-bit ones reduced to 8 bits, float (linear) samples
/// through their 8-bit sRGB codes; `name` appears in the error for a file that is not RGB or RGBA.
YuvImage yuvFromDecoded(const DecodedImage& image, const std::string& name);
/// The same from a linear colour image through its 8-bit sRGB codes.
YuvImage yuvFromColor(const ColorImage& image);
/// One frame of raw planar 8-bit YUV; throws sosvr::Error("<name>: …") when the byte count is not one frame's.
YuvImage parseRawYuv(std::span<const std::byte> bytes, int width, int height, YuvLayout layout, const std::string& name);

}  // namespace sosvr
