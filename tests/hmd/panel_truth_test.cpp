// The truth on a headset's panel, traced through the lens: where the panel and the eye buffer are both sharp, it is
// the rectilinear eye truth resampled through the lens mapping the distortion mesh interpolates (per channel), and it
// knows which panel pixels the lenses show.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/hmd/optics/panel_truth.hpp"

namespace sosvr::hmd {
namespace {

// The CV1's optics (its chromatic aberration included) on a panel of 288 × 160 pixels: the same lens in metres.
ViewerProfile smallCv1() {
  nlohmann::json doc = {{"name", "CV1 optics, small panel"},     {"model", "panotools"},
                        {"coefficients", {0.098, 0.324, -0.241, 0.819}}, {"chromatic_aberration", {0.99524, 1.0, 1.00081}},
                        {"screen_size_px", {288, 160}},           {"screen_size_m", {0.1296, 0.0720}},
                        {"lens_separation_m", 0.0635},            {"lens_center_y_m", 0.0360},
                        {"radius_scale_m", 0.0330},               {"image_distance_m", 0.0300}};
  const std::string text = doc.dump();
  return parseViewerProfile(std::as_bytes(std::span(text)), "small_cv1.json");
}

// Channel `c` of `image` (linear) at continuous pixel coordinates, bilinear, edges clamped.
float bilinear(const ColorImage& image, double x, double y, int c) {
  const double fx = std::clamp(x - 0.5, 0.0, image.width - 1.0), fy = std::clamp(y - 0.5, 0.0, image.height - 1.0);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
  const double ax = fx - x0, ay = fy - y0;
  auto at = [&](int px, int py) { return image.rgb[(static_cast<size_t>(py) * image.width + px) * 3 + c]; };
  return static_cast<float>((1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x1, y0)) + ay * ((1 - ax) * at(x0, y1) + ax * at(x1, y1)));
}

// The panel as the mesh would draw the eye truths: each pixel's channel sampled where the lens maps it in its eye,
// at the panel truth's n × n points of the pixel (the same box filter, so that the two differ by resampling alone).
ColorImage throughTheLens(const ViewerProfile& p, const std::array<ColorImage, 2>& eyeTruths, int n) {
  ColorImage out(p.screen_width_px, p.screen_height_px);
  const int half = p.screen_width_px / 2;
  for (int v = 0; v < out.height; ++v)
    for (int u = 0; u < out.width; ++u) {
      const int side = u < half ? 0 : 1;
      const Eye eye = side == 0 ? Eye::Left : Eye::Right;
      const ColorImage& truth = eyeTruths[static_cast<size_t>(side)];
      glm::vec3 colour(0.0f);
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
          const double x = u + (a + 0.5) / n, y = v + (b + 0.5) / n;
          const glm::dvec2 ndc(2.0 * (x - side * half) / half - 1.0, 1.0 - 2.0 * y / out.height);
          for (int c = 0; c < 3; ++c) {
            const glm::dvec2 uv = eyeUvFromTangent(eyeFov(p, eye), tangentFromScreen(p, eye, ndc, c));
            if (uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1) colour[c] += bilinear(truth, uv.x * truth.width, uv.y * truth.height, c);
          }
        }
      out.set(u, v, colour / static_cast<float>(n * n));
    }
  return out;
}

TEST(PanelTruth, IsTheEyeTruthResampledThroughTheLensWhereBothAreSharp) {
  const ViewerProfile p = smallCv1();
  const Scene scene = makeBuiltinScene("room");
  const auto poses = eyePoses(Pose{}, RenderMode::Stereo6Dof);
  TraceOptions options;
  options.samplesPerAxis = 2;
  const PanelTruth panel = tracePanelTruth(scene, p, {poses[0], poses[1]}, options);
  TraceOptions centres;  // the eye truths at one sample per pixel: eight times finer, they need no more (qemu runs this)
  centres.samplesPerAxis = 1;
  ASSERT_EQ(panel.color.width, 288);
  // The eye truths eight times finer than the panel's pixels, so that resampling them blurs an eighth of one: the
  // agreement grows with their resolution (measured on this 288x160 panel: 30.96 dB at 4x with 2x2 samples per eye
  // pixel, 32.56 at 6x, 33.64 at 8x with one; on a 432x240 one, 31.4 at 3x and 34.2 at 6x), which a mapping off by
  // any shift or flip would not.
  std::array<ColorImage, 2> eyes;
  for (int side = 0; side < 2; ++side)
    eyes[static_cast<size_t>(side)] =
        traceEyeView(scene, EyeCamera{poses[static_cast<size_t>(side)], eyeFov(p, side == 0 ? Eye::Left : Eye::Right), 1152, 1280}, centres).color;
  const ColorImage resampled = throughTheLens(p, eyes, options.samplesPerAxis);
  // Sharp: shown, and away from the truth's depth edges (psnr's mask marks the pixels left out).
  const std::vector<std::uint8_t> edges = depthEdgeMask(panel.distance);
  std::vector<std::uint8_t> leftOut(panel.shown.size());
  size_t shown = 0;
  for (size_t i = 0; i < leftOut.size(); ++i) leftOut[i] = !panel.shown[i] || edges[i], shown += panel.shown[i];
  // The lenses show most of the panel (the CV1's eye FOV is cut at the viewport's edge midpoints: corners are black).
  EXPECT_GT(shown, leftOut.size() * 8 / 10);
  EXPECT_LT(shown, leftOut.size());
  const double agreement = psnr(panel.color, resampled, &leftOut);
  std::printf("panel truth against the eye truth through the lens: %.2f dB over %zu sharp pixels\n", agreement,
              static_cast<size_t>(std::count(leftOut.begin(), leftOut.end(), std::uint8_t{0})));
  EXPECT_GT(agreement, 31.0);  // measured 33.64
  // The check can tell: the eyes swapped (6.4 cm of parallax at 1.5–3 m: measured 23.4 dB) or upside down are far below.
  const ColorImage swapped = throughTheLens(p, {eyes[1], eyes[0]}, options.samplesPerAxis);
  EXPECT_LT(psnr(panel.color, swapped, &leftOut), agreement - 8.0);
  std::array<ColorImage, 2> flipped = eyes;
  for (ColorImage& image : flipped)
    for (int y = 0; y < image.height / 2; ++y)
      std::swap_ranges(image.rgb.begin() + static_cast<long>(y) * image.width * 3, image.rgb.begin() + static_cast<long>(y + 1) * image.width * 3,
                       image.rgb.begin() + static_cast<long>(image.height - 1 - y) * image.width * 3);
  EXPECT_LT(psnr(panel.color, throughTheLens(p, flipped, options.samplesPerAxis), &leftOut), agreement - 8.0);
}

}  // namespace
}  // namespace sosvr::hmd
