#include "sosvr/core/data/yuv_image.hpp"

#include <algorithm>
#include <cmath>

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {

namespace {

// floor((n + d / 2) / d) for the README's formulas (denominators even, numerators possibly negative).
std::int64_t roundHalfUp(std::int64_t numerator, std::int64_t denominator) {
  const std::int64_t n = numerator + denominator / 2;
  return n >= 0 ? n / denominator : -((-n + denominator - 1) / denominator);
}

std::uint8_t clip8(std::int64_t v) { return static_cast<std::uint8_t>(std::clamp<std::int64_t>(v, 0, 255)); }

}  // namespace

YuvLayout parseYuvLayout(const std::string& name) {
  if (name == "yuv444p") return YuvLayout::Yuv444p;
  if (name == "yuv420p") return YuvLayout::Yuv420p;
  throw Error("unknown YUV format '" + name + "' (expected yuv444p or yuv420p)");
}

YuvImage yuvFromRgb8(std::span<const std::uint8_t> rgb, int width, int height) {
  YuvImage out{width, height, {}};
  const size_t n = static_cast<size_t>(width) * height;
  for (auto& p : out.planes) p.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const std::int64_t r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
    // Y' = 0.2126 R + 0.7152 G + 0.0722 B; Y = 16 + 219 Y'/255, Cb = 128 + 224 (B - Y')/(1.8556 * 255),
    // Cr = 128 + 224 (R - Y')/(1.5748 * 255), in integers scaled by 10000 (the README's exact form).
    out.planes[0][i] = clip8(16 + roundHalfUp(219 * (2126 * r + 7152 * g + 722 * b), 2550000));
    out.planes[1][i] = clip8(128 + roundHalfUp(224 * (-2126 * r - 7152 * g + 9278 * b), 4731780));
    out.planes[2][i] = clip8(128 + roundHalfUp(224 * (7874 * r - 7152 * g - 722 * b), 4015740));
  }
  return out;
}

YuvImage yuvFromDecoded(const DecodedImage& image, const std::string& name) {
  if (image.channels != 3 && image.channels != 4)
    throw Error(name + ": needs 3 or 4 channels (RGB or RGBA), found " + std::to_string(image.channels));
  const size_t n = static_cast<size_t>(image.width) * image.height;
  std::vector<std::uint8_t> codes(n * 3);
  for (size_t i = 0; i < n; ++i)
    for (size_t c = 0; c < 3; ++c) {
      const float v = image.samples[i * static_cast<size_t>(image.channels) + c];
      codes[i * 3 + c] = image.storedAsFloat ? linearToSrgb8(v) : clip8(std::lround(v * 255.0f));
    }
  return yuvFromRgb8(codes, image.width, image.height);
}

YuvImage yuvFromColor(const ColorImage& image) {
  std::vector<std::uint8_t> codes(image.rgb.size());
  for (size_t i = 0; i < codes.size(); ++i) codes[i] = linearToSrgb8(image.rgb[i]);
  return yuvFromRgb8(codes, image.width, image.height);
}

YuvImage parseRawYuv(std::span<const std::byte> bytes, int width, int height, YuvLayout layout, const std::string& name) {
  if (width < 1 || height < 1) throw Error(name + ": YUV size must be at least 1x1");
  const size_t n = static_cast<size_t>(width) * height;
  const int cw = layout == YuvLayout::Yuv420p ? (width + 1) / 2 : width, ch = layout == YuvLayout::Yuv420p ? (height + 1) / 2 : height;
  const size_t chroma = static_cast<size_t>(cw) * ch;
  const size_t expected = n + 2 * chroma;
  if (bytes.size() != expected)
    throw Error(name + ": " + std::to_string(bytes.size()) + " bytes, but one " + std::to_string(width) + "x" + std::to_string(height) +
                (layout == YuvLayout::Yuv420p ? " yuv420p" : " yuv444p") + " frame is " + std::to_string(expected));
  YuvImage out{width, height, {}};
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  out.planes[0].assign(data, data + n);
  for (int p = 1; p < 3; ++p) {
    const std::uint8_t* plane = data + n + static_cast<size_t>(p - 1) * chroma;
    out.planes[static_cast<size_t>(p)].resize(n);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        out.planes[static_cast<size_t>(p)][static_cast<size_t>(y) * width + x] =
            layout == YuvLayout::Yuv420p ? plane[static_cast<size_t>(y / 2) * cw + x / 2] : plane[static_cast<size_t>(y) * cw + x];
  }
  return out;
}

}  // namespace sosvr
