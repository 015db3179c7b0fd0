#include "sosvr/core/metrics/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/srgb.hpp"

namespace sosvr {

namespace {

std::vector<float> displayValues(const ColorImage& img) {
  std::vector<float> out(img.rgb.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = linearToSrgb(std::clamp(img.rgb[i], 0.0f, 1.0f));
  return out;
}

void requireSameSize(const ColorImage& a, const ColorImage& b) {
  if (a.width != b.width || a.height != b.height)
    throw Error("images to compare differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                std::to_string(b.width) + "x" + std::to_string(b.height));
}

}  // namespace

// The mean squared difference of the display values, summed in double precision (OpenImageIO's compare, which a test
// holds this to, sums the same way); masked pixels are left out of the mean.
double psnr(const ColorImage& a, const ColorImage& b, const std::vector<std::uint8_t>* mask) {
  requireSameSize(a, b);
  const std::vector<float> va = displayValues(a), vb = displayValues(b);
  double sum = 0.0;
  size_t kept = 0;
  for (size_t i = 0, n = va.size() / 3; i < n; ++i) {
    if (mask && (*mask)[i]) continue;
    ++kept;
    for (size_t c = 0; c < 3; ++c) {
      const double d = static_cast<double>(va[i * 3 + c]) - static_cast<double>(vb[i * 3 + c]);
      sum += d * d;
    }
  }
  if (kept == 0 || sum == 0.0) return std::numeric_limits<double>::infinity();
  return -10.0 * std::log10(sum / static_cast<double>(3 * kept));
}

ColorImage errorMap(const ColorImage& a, const ColorImage& b, double gain) {
  requireSameSize(a, b);
  const std::vector<float> va = displayValues(a), vb = displayValues(b);
  ColorImage out(a.width, a.height);
  for (size_t i = 0; i < va.size() / 3; ++i) {
    const double e = gain * (std::abs(va[i * 3] - vb[i * 3]) + std::abs(va[i * 3 + 1] - vb[i * 3 + 1]) + std::abs(va[i * 3 + 2] - vb[i * 3 + 2])) / 3.0;
    // The ramp is defined on display values; writeColorImage sRGB-encodes, so store its linear equivalent.
    for (int c = 0; c < 3; ++c) out.rgb[i * 3 + static_cast<size_t>(c)] = srgbToLinear(static_cast<float>(std::clamp(3.0 * e - c, 0.0, 1.0)));
  }
  return out;
}

std::vector<std::uint8_t> depthEdgeMask(const DepthImage& truth, int radius, double relative) {
  const int w = truth.width, h = truth.height;
  auto at = [&](int x, int y) { return static_cast<double>(truth.values[static_cast<size_t>(y) * w + x]); };
  auto apart = [&](double a, double b) {
    if (std::isinf(a) || std::isinf(b)) return std::isinf(a) != std::isinf(b);
    return std::abs(a - b) > relative * std::min(a, b);
  };
  std::vector<std::uint8_t> discontinuity(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool right = x + 1 < w && apart(at(x, y), at(x + 1, y)), down = y + 1 < h && apart(at(x, y), at(x, y + 1));
      if (right) discontinuity[static_cast<size_t>(y) * w + x] = discontinuity[static_cast<size_t>(y) * w + x + 1] = 1;
      if (down) discontinuity[static_cast<size_t>(y) * w + x] = discontinuity[static_cast<size_t>(y + 1) * w + x] = 1;
    }
  std::vector<std::uint8_t> mask(discontinuity.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!discontinuity[static_cast<size_t>(y) * w + x]) continue;
      for (int v = std::max(0, y - radius); v <= std::min(h - 1, y + radius); ++v)
        for (int u = std::max(0, x - radius); u <= std::min(w - 1, x + radius); ++u) mask[static_cast<size_t>(v) * w + u] = 1;
    }
  return mask;
}

double ssim(const ColorImage& a, const ColorImage& b) {
  requireSameSize(a, b);
  const int w = a.width, h = a.height;
  auto luma = [&](const ColorImage& img) {
    const std::vector<float> v = displayValues(img);
    std::vector<double> y(static_cast<size_t>(w) * h);
    for (size_t i = 0; i < y.size(); ++i) y[i] = 0.2126 * v[i * 3] + 0.7152 * v[i * 3 + 1] + 0.0722 * v[i * 3 + 2];
    return y;
  };
  return ssimOfPlanes(luma(a), luma(b), w, h);
}

double ssimOfPlanes(const std::vector<double>& x, const std::vector<double>& y, int w, int h) {
  if (x.size() != y.size() || x.size() != static_cast<size_t>(w) * h) throw Error("SSIM: fields of different sizes");
  constexpr int kRadius = 5;
  double kernel[2 * kRadius + 1], total = 0.0;
  for (int i = -kRadius; i <= kRadius; ++i) total += kernel[i + kRadius] = std::exp(-i * i / (2.0 * 1.5 * 1.5));
  for (double& k : kernel) k /= total;
  // Separable Gaussian blur of a field, clamping at the borders.
  auto blur = [&](const std::vector<double>& in) {
    std::vector<double> tmp(in.size()), out(in.size());
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c) {
        double s = 0.0;
        for (int i = -kRadius; i <= kRadius; ++i) s += kernel[i + kRadius] * in[static_cast<size_t>(r) * w + std::clamp(c + i, 0, w - 1)];
        tmp[static_cast<size_t>(r) * w + c] = s;
      }
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c) {
        double s = 0.0;
        for (int i = -kRadius; i <= kRadius; ++i) s += kernel[i + kRadius] * tmp[static_cast<size_t>(std::clamp(r + i, 0, h - 1)) * w + c];
        out[static_cast<size_t>(r) * w + c] = s;
      }
    return out;
  };
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (size_t i = 0; i < x.size(); ++i) xx[i] = x[i] * x[i], yy[i] = y[i] * y[i], xy[i] = x[i] * y[i];
  const auto mx = blur(x), my = blur(y), sxx = blur(xx), syy = blur(yy), sxy = blur(xy);
  constexpr double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i], cxy = sxy[i] - mx[i] * my[i];
    sum += ((2 * mx[i] * my[i] + c1) * (2 * cxy + c2)) / ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
  }
  return sum / static_cast<double>(x.size());
}

DistanceAgreement compareDistances(const DepthImage& rendered, const DepthImage& truth, const std::vector<std::uint8_t>* skip) {
  if (skip && skip->size() != rendered.values.size()) throw Error("distance comparison: the skip mask does not match the image");
  DistanceAgreement out;
  for (int v = 0; v < rendered.height; ++v) {
    const int tv = std::min(truth.height - 1, static_cast<int>((v + 0.5) * truth.height / rendered.height));
    for (int u = 0; u < rendered.width; ++u) {
      const size_t i = static_cast<size_t>(v) * rendered.width + u;
      if (skip && (*skip)[i]) continue;
      const int tu = std::min(truth.width - 1, static_cast<int>((u + 0.5) * truth.width / rendered.width));
      const float d = rendered.values[i], t = truth.at(tu, tv);
      ++out.pixels;
      if (std::isinf(d) != std::isinf(t)) ++out.farFieldMismatches;
      else if (!std::isinf(t)) out.relativeErrors.push_back(std::abs(d - t) / t);
    }
  }
  return out;
}

}  // namespace sosvr
