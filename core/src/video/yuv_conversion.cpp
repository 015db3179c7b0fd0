#include "sosvr/core/video/yuv_conversion.hpp"

#include <algorithm>
#include <cmath>

#include <glm/mat4x4.hpp>

namespace sosvr {

namespace {

struct LumaWeights {
  double kr, kb;
};

LumaWeights weightsOf(YuvMatrix matrix) {
  switch (matrix) {
    case YuvMatrix::Bt601: return {0.299, 0.114};
    case YuvMatrix::Bt709: return {0.2126, 0.0722};
    case YuvMatrix::Bt2020: return {0.2627, 0.0593};
  }
  return {0.2126, 0.0722};
}

// Normalised codes (code / 255) to Y' in [0, 1] and Cb, Cr in [-0.5, 0.5]: (Y', Cb, Cr, 1) = R · (y, cb, cr, 1).
glm::dmat4 rangeExpansion(YuvRange range) {
  glm::dmat4 m(1.0);  // columns: GLM is column-major, m[col][row]
  if (range == YuvRange::Limited) {
    m[0][0] = 255.0 / 219.0;
    m[1][1] = m[2][2] = 255.0 / 224.0;
    m[3][0] = -16.0 / 219.0;
    m[3][1] = m[3][2] = -128.0 / 224.0;
  } else {
    m[3][1] = m[3][2] = -128.0 / 255.0;
  }
  return m;
}

// (Y', Cb, Cr, 1) to (R', G', B', 1).
glm::dmat4 matrixToRgb(YuvMatrix matrix) {
  const auto [kr, kb] = weightsOf(matrix);
  const double kg = 1.0 - kr - kb;
  glm::dmat4 m(1.0);
  m[0][0] = m[0][1] = m[0][2] = 1.0;                 // Y' into R, G, B
  m[1][0] = 0.0;                                      // Cb
  m[1][1] = -2.0 * (1.0 - kb) * kb / kg;
  m[1][2] = 2.0 * (1.0 - kb);
  m[2][0] = 2.0 * (1.0 - kr);                         // Cr
  m[2][1] = -2.0 * (1.0 - kr) * kr / kg;
  m[2][2] = 0.0;
  return m;
}

std::uint8_t clampedCode(double value, double low, double high) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(value), std::lround(low), std::lround(high)));
}

}  // namespace

std::string yuvColourText(const YuvColour& colour) {
  std::string out = colour.matrix == YuvMatrix::Bt601 ? "bt601" : colour.matrix == YuvMatrix::Bt709 ? "bt709" : "bt2020";
  out += colour.range == YuvRange::Limited ? " limited" : " full";
  out += colour.siting == ChromaSiting::Left ? ", left chroma" : colour.siting == ChromaSiting::Center ? ", centre chroma" : ", top-left chroma";
  return out;
}

glm::dmat4 yuvToRgb(const YuvColour& colour) { return matrixToRgb(colour.matrix) * rangeExpansion(colour.range); }

glm::dmat4 rgbToYuv(const YuvColour& colour) { return glm::inverse(yuvToRgb(colour)); }

double horizontalSitingOffset(ChromaSiting siting) { return siting == ChromaSiting::Center ? 1.0 : 0.5; }
double verticalSitingOffset(ChromaSiting siting) { return siting == ChromaSiting::TopLeft ? 0.5 : 1.0; }

double chromaCoordinate(int x, double sitingOffset) { return (x + 0.5 - sitingOffset) / 2.0; }

void rgb8ToYuv420(std::span<const std::uint8_t> rgb, int width, int height, const YuvColour& colour,
                  std::array<std::vector<std::uint8_t>, 3>& planes) {
  const glm::dmat4 m = rgbToYuv(colour);
  const int cw = (width + 1) / 2, ch = (height + 1) / 2;
  const bool limited = colour.range == YuvRange::Limited;
  const double lumaLow = limited ? 16 : 0, lumaHigh = limited ? 235 : 255, chromaLow = limited ? 16 : 0, chromaHigh = limited ? 240 : 255;
  planes[0].assign(static_cast<size_t>(width) * height, 0);
  planes[1].assign(static_cast<size_t>(cw) * ch, 0);
  planes[2].assign(static_cast<size_t>(cw) * ch, 0);
  for (int by = 0; by < ch; ++by)
    for (int bx = 0; bx < cw; ++bx) {
      glm::dvec2 chroma(0.0);
      int count = 0;
      for (int y = 2 * by; y < std::min(height, 2 * by + 2); ++y)
        for (int x = 2 * bx; x < std::min(width, 2 * bx + 2); ++x) {
          const size_t i = (static_cast<size_t>(y) * width + x) * 3;
          const glm::dvec4 yuv = m * glm::dvec4(rgb[i] / 255.0, rgb[i + 1] / 255.0, rgb[i + 2] / 255.0, 1.0);
          planes[0][static_cast<size_t>(y) * width + x] = clampedCode(yuv.x * 255.0, lumaLow, lumaHigh);
          chroma += glm::dvec2(yuv.y, yuv.z);
          ++count;
        }
      chroma *= 255.0 / count;
      planes[1][static_cast<size_t>(by) * cw + bx] = clampedCode(chroma.x, chromaLow, chromaHigh);
      planes[2][static_cast<size_t>(by) * cw + bx] = clampedCode(chroma.y, chromaLow, chromaHigh);
    }
}

std::vector<float> yuv420ToRgb(const std::array<std::vector<std::uint8_t>, 3>& planes, int width, int height, const YuvColour& colour) {
  const glm::dmat4 m = yuvToRgb(colour);
  const int cw = (width + 1) / 2, ch = (height + 1) / 2;
  const double hOffset = horizontalSitingOffset(colour.siting), vOffset = verticalSitingOffset(colour.siting);
  // Bilinear weights per column and per row, as GL_LINEAR with GL_CLAMP_TO_EDGE computes them.
  struct Tap {
    int a, b;
    double t;
  };
  auto taps = [](int n, int samples, double offset) {
    std::vector<Tap> out(static_cast<size_t>(n));
    for (int x = 0; x < n; ++x) {
      const double u = std::clamp(chromaCoordinate(x, offset), 0.0, static_cast<double>(samples - 1));
      const int a = static_cast<int>(std::floor(u));
      out[static_cast<size_t>(x)] = {a, std::min(a + 1, samples - 1), u - a};
    }
    return out;
  };
  const std::vector<Tap> columns = taps(width, cw, hOffset), rows = taps(height, ch, vOffset);
  std::vector<float> rgb(static_cast<size_t>(width) * height * 3);
  for (int y = 0; y < height; ++y) {
    const Tap& r = rows[static_cast<size_t>(y)];
    for (int x = 0; x < width; ++x) {
      const Tap& c = columns[static_cast<size_t>(x)];
      auto chroma = [&](const std::vector<std::uint8_t>& plane) {
        auto at = [&](int cx, int cy) { return static_cast<double>(plane[static_cast<size_t>(cy) * cw + cx]); };
        const double top = at(c.a, r.a) + (at(c.b, r.a) - at(c.a, r.a)) * c.t;
        const double bottom = at(c.a, r.b) + (at(c.b, r.b) - at(c.a, r.b)) * c.t;
        return (top + (bottom - top) * r.t) / 255.0;
      };
      const glm::dvec4 out = m * glm::dvec4(planes[0][static_cast<size_t>(y) * width + x] / 255.0, chroma(planes[1]), chroma(planes[2]), 1.0);
      const size_t i = (static_cast<size_t>(y) * width + x) * 3;
      for (int k = 0; k < 3; ++k) rgb[i + static_cast<size_t>(k)] = static_cast<float>(std::clamp(out[k], 0.0, 1.0));
    }
  }
  return rgb;
}

}  // namespace sosvr
