// The CPU reference renderer and the per-frame decisions it shares with the GLES renderer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/render_geometry.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/render/reference_renderer.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"

namespace sosvr {
namespace {

TEST(RenderGeometry, PicksTheHypothesesWhoseVantageIsNearest) {
  // Looking forward (−z) from the upper right of the rig: the right panoramas' forward rays start at +ρ x̂.
  Pose eye;
  eye.position = {0.15, 0.1, 0.0};
  EXPECT_EQ(selectHypotheses(SosParams{}, eye, 1), std::vector<int>({1}));     // top_right
  EXPECT_EQ(selectHypotheses(SosParams{}, eye, 2), std::vector<int>({1, 3}));  // + bottom_right
  EXPECT_EQ(selectHypotheses(SosParams{}, eye, 4), std::vector<int>({0, 1, 2, 3}));
  // Turned around (+z), the right-hand vantage flips to −x: top_left becomes nearest.
  eye.orientation = glm::angleAxis(std::numbers::pi, glm::dvec3(0, 1, 0));
  EXPECT_EQ(selectHypotheses(SosParams{}, eye, 1), std::vector<int>({0}));
}

TEST(RenderGeometry, FarFieldIsWhereParallaxDropsBelowHalfAPixel) {
  EyeCamera eye{Pose{}, Fov::symmetricDegrees(90, 90), 1000, 1000};
  eye.pose.position = {0.1, 0.0, 0.0};
  const double pixel = 2.0 / 1000.0;  // tan 45° · 2 over 1000 pixels
  EXPECT_NEAR(pixelAngle(eye), pixel, 1e-15);
  EXPECT_NEAR(farFieldDistance(SosParams{}, eye), (0.1 + 0.2 + 0.1) / (0.5 * pixel), 1e-9);
}

TEST(RenderGeometry, SplatSizeFollowsMagnification) {
  // A sample 0.01 rad wide at 2 m, seen from 1 m on axis with 500 px per unit tangent: 0.02 rad → 10 px.
  EXPECT_EQ(splatPointSize(0.01, 2.0, 1.0, 0.0, 0.0, 500.0, 64), 10);
  // Off axis the image plane stretches by 1 + x² + y².
  EXPECT_EQ(splatPointSize(0.01, 2.0, 1.0, 1.0, 0.0, 500.0, 64), 20);
  EXPECT_EQ(splatPointSize(0.01, 2.0, 1.0, 0.0, 0.0, 500.0, 16 / 2), 8);  // clamped
  EXPECT_EQ(splatPointSize(1e-5, 2.0, 1.0, 0.0, 0.0, 500.0, 16), 1);
  EXPECT_NEAR(depthSampleAngle(4096, 2048, 0.0, 2), 2 * std::numbers::pi / 2048, 1e-15);
}

TEST(ReferenceRenderer, ReproducesAClosedRoomFromInsideTheVolume) {
  const Scene scene = makeBuiltinScene("room");
  TraceOptions trace;
  trace.samplesPerAxis = 2;
  const SosDataset dataset = traceSos(scene, SosParams{}, 256, 128, trace);
  EyeCamera eye{Pose{glm::dvec3(0.1, -0.05, 0.05), glm::angleAxis(0.5, glm::dvec3(0, 1, 0))}, Fov::symmetricDegrees(90, 90), 64, 64};
  const EyeView truth = traceEyeView(scene, eye, trace);
  // Distances: a splat carries its centre's distance over its footprint (large here: 4 eye pixels per panorama
  // texel), so grazing floors and walls stray; one refinement step puts them back on the panorama's depth surface.
  auto medianDistanceError = [&](const RenderedEye& r) {
    std::vector<double> errors;
    for (size_t i = 0; i < r.distance.values.size(); ++i)
      errors.push_back(std::abs(r.distance.values[i] / truth.distance.values[i] - 1.0));
    std::sort(errors.begin(), errors.end());
    return errors[errors.size() / 2];
  };
  RenderSettings refined;
  refined.refineIterations = 1;
  const RenderedEye r = renderReference(dataset, eye, RenderSettings{});
  const RenderedEye rr = renderReference(dataset, eye, refined);
  EXPECT_EQ(r.holeFraction, 0.0);  // a closed room seen from inside the volume: nothing unrecorded
  EXPECT_GT(psnr(r.color, truth.color), 26.0);
  EXPECT_LT(medianDistanceError(rr), 0.01);
  EXPECT_LT(medianDistanceError(rr), 0.75 * medianDistanceError(r));
}

TEST(ReferenceRenderer, EyeScaleRendersSmaller) {
  Scene stars;
  stars.build();
  TraceOptions trace;
  trace.samplesPerAxis = 1;
  const SosDataset dataset = traceSos(stars, SosParams{}, 64, 32, trace);
  RenderSettings s;
  s.eyeScale = 0.5;
  const RenderedEye r = renderReference(dataset, EyeCamera{Pose{}, Fov::symmetricDegrees(90, 90), 40, 30}, s);
  EXPECT_EQ(r.color.width, 20);
  EXPECT_EQ(r.color.height, 15);
  s.eyeScale = 1.5;
  EXPECT_THROW(renderReference(dataset, EyeCamera{Pose{}, Fov::symmetricDegrees(90, 90), 40, 30}, s), Error);
}

TEST(Metrics, PsnrAndSsimOnDisplayValues) {
  ColorImage a(32, 32), b(32, 32);
  for (size_t i = 0; i < a.rgb.size(); ++i) a.rgb[i] = b.rgb[i] = static_cast<float>(i % 97) / 97.0f;
  EXPECT_TRUE(std::isinf(psnr(a, b)));
  EXPECT_NEAR(ssim(a, b), 1.0, 1e-12);
  b.rgb[0] = 1.0f;  // one sample off by (1 − 0)… in display (sRGB) terms: a full-scale error
  EXPECT_NEAR(psnr(a, b), 10.0 * std::log10(32.0 * 32.0 * 3.0), 1e-3);
  std::vector<std::uint8_t> mask(32 * 32, 0);
  mask[0] = 1;
  EXPECT_TRUE(std::isinf(psnr(a, b, &mask)));
  EXPECT_LT(ssim(a, b), 1.0);
  EXPECT_THROW(psnr(a, ColorImage(8, 8)), Error);
}

TEST(Metrics, SsimOfFlatImagesHasItsClosedForm) {
  // Zero variance leaves only the luminance term: (2 μx μy + C1) / (μx² + μy² + C1), C1 = 0.01².
  ColorImage a(24, 24), b(24, 24);
  std::fill(a.rgb.begin(), a.rgb.end(), srgbToLinear(0.5f));
  std::fill(b.rgb.begin(), b.rgb.end(), srgbToLinear(0.25f));
  const double x = 0.5, y = 0.25, c1 = 1e-4;
  EXPECT_NEAR(ssim(a, b), (2 * x * y + c1) / (x * x + y * y + c1), 1e-5);
  // Display-value PSNR of a uniform 0.25 error: 20·log10(1/0.25).
  EXPECT_NEAR(psnr(a, b), 20.0 * std::log10(4.0), 1e-4);
  const ColorImage map = errorMap(a, b, 4.0);  // error 0.25 × gain 4 = full scale: white
  EXPECT_NEAR(map.rgb[0], 1.0f, 1e-6);
  EXPECT_NEAR(map.rgb[2], 1.0f, 1e-6);
}

// SSIM against a reference computation written here from the definition (Wang et al. 2004, eq. 13): an 11x11
// Gaussian window of sigma 1.5 normalized to sum 1, the window's mean, variances and covariance as centred sums
// (not metrics.cpp's separable E[x^2] - mean^2), K1 = 0.01 and K2 = 0.03 for a range of 1, the map's mean. At the
// borders the window's samples clamp to the edge, as metrics.cpp documents (Wang's MATLAB code instead averages only
// the windows wholly inside; both are the same formula). On textured fields, where the structure and contrast terms
// matter: a ramp with a checker, against a blurred, noisier, shifted and dimmed copy.
double referenceSsim(const std::vector<double>& x, const std::vector<double>& y, int w, int h) {
  double window[11][11], total = 0.0;
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 11; ++j) total += window[i][j] = std::exp(-((i - 5) * (i - 5) + (j - 5) * (j - 5)) / (2 * 1.5 * 1.5));
  auto at = [&](const std::vector<double>& f, int r, int c) {
    return f[static_cast<size_t>(std::clamp(r, 0, h - 1)) * w + std::clamp(c, 0, w - 1)];
  };
  const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
  double sum = 0.0;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      double mx = 0, my = 0;
      for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) {
          mx += window[i][j] / total * at(x, r + i - 5, c + j - 5);
          my += window[i][j] / total * at(y, r + i - 5, c + j - 5);
        }
      double vx = 0, vy = 0, cxy = 0;
      for (int i = 0; i < 11; ++i)
        for (int j = 0; j < 11; ++j) {
          const double dx = at(x, r + i - 5, c + j - 5) - mx, dy = at(y, r + i - 5, c + j - 5) - my;
          vx += window[i][j] / total * dx * dx;
          vy += window[i][j] / total * dy * dy;
          cxy += window[i][j] / total * dx * dy;
        }
      sum += (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
    }
  return sum / (static_cast<double>(w) * h);
}

TEST(Metrics, SsimMatchesTheDefinitionOnTexturedImages) {
  const int w = 40, h = 30;
  std::vector<double> x(static_cast<size_t>(w) * h), blurred(x.size()), y(x.size());
  unsigned state = 7u;
  auto noise = [&] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) / double(1u << 24) - 0.5;
  };
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) x[static_cast<size_t>(r) * w + c] = 0.2 + 0.5 * c / w + 0.2 * (((r / 3) + (c / 3)) % 2) + 0.05 * noise();
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      double s = 0.0;
      for (int d = -1; d <= 1; ++d) s += x[static_cast<size_t>(r) * w + std::clamp(c + 1 + d, 0, w - 1)] / 3.0;  // shifted by 1
      blurred[static_cast<size_t>(r) * w + c] = s;
    }
  for (size_t i = 0; i < y.size(); ++i) y[i] = 0.9 * blurred[i] + 0.08 * noise();
  const std::vector<std::pair<const std::vector<double>*, const char*>> pairs = {{&x, "itself"}, {&blurred, "blurred"}, {&y, "degraded"}};
  double previous = 2.0;
  for (const auto& [other, name] : pairs) {
    const double expected = referenceSsim(x, *other, w, h);
    EXPECT_NEAR(ssimOfPlanes(x, *other, w, h), expected, 1e-9) << name;
    EXPECT_LT(expected, previous) << name << ": each degradation scores lower";  // the reference is not degenerate
    previous = expected;
    std::printf("[ %s ] SSIM %.6f\n", name, expected);
  }
  EXPECT_NEAR(previous, 0.5, 0.45);  // textured and degraded: far from both 0 and 1
}

}  // namespace
}  // namespace sosvr
