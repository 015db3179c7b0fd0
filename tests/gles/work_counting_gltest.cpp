// The renderer's counted work (EyeStats::work, what `sosvr bench --json` reports): each stage's fragments against an
// independent count, the classes covering every pixel exactly once, and counting changing no pixel.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "require.hpp"
#include "gles/render_fixture.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/render_geometry.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/render/depth_edges.hpp"
#include "sosvr/core/render/reference_renderer.hpp"
#include "sosvr/gles/sos_renderer.hpp"

namespace sosvr::gles {
namespace {

using test::poseLooking;
using test::testEye;

// The fragments GL rasterizes for the splat of panorama k, counted in double on the CPU: every point as core sizes
// it, grown by twice the closing radius, its pixels those whose centres lie in its square, clipped to the binned
// target with its guard band. A point centred outside the target is dropped whole under GLES 3.0's rule
// (`dropOutside`); Mesa's llvmpipe clips its fragments instead. Either way no pixel read changes (splatGuardPixels).
std::uint64_t cpuSplatFragments(const SosDataset& dataset, int k, const EyeCamera& eye, const RenderSettings& s, double farDistance,
                                bool dropOutside) {
  const SosParams& params = dataset.manifest.params;
  const DepthImage& depth = dataset.panoramas[static_cast<size_t>(k)].depth;
  const PanoramaGrid grid{depth.width, depth.height};
  const int bin = s.binFactor(), guard = splatGuardPixels(s.maxPointSize, s.closingRadius);
  EyeCamera binned = eye;
  binned.width *= bin;
  binned.height *= bin;
  const double tl = std::tan(binned.fov.angleLeft), tr = std::tan(binned.fov.angleRight);
  const double tu = std::tan(binned.fov.angleUp), td = std::tan(binned.fov.angleDown);
  const int targetWidth = binned.width + 2 * guard, targetHeight = binned.height + 2 * guard;
  std::uint64_t fragments = 0;
  forEachSplatSample(depth, s.depthDownsample, s.edgeDensity, [&](int x, int y, int factor) {
    const double d = depth.at(x, y);
    if (!std::isfinite(d) || (s.skipFarField && d > farDistance)) return;
    const double el = grid.elevation(y + 0.5);
    const auto p = binned.project(forwardMap(params, kPanoramas[static_cast<size_t>(k)], grid.azimuth(x + 0.5), el, 1.0 / d));
    if (!p) return;
    const double xn = tl + p->x / binned.width * (tr - tl), yn = tu - p->y / binned.height * (tu - td);
    const int size = splatPointSize(depthSampleAngle(depth.width, depth.height, el, factor), d, p->distance, xn, yn,
                                    binned.width / (tr - tl), s.maxPointSize) + 2 * s.closingRadius;
    const double gx = p->x + guard, gy = p->y + guard;
    if (dropOutside && (gx < 0.0 || gy < 0.0 || gx > targetWidth || gy > targetHeight)) return;
    const int x0 = static_cast<int>(std::ceil(gx - 0.5 * size - 0.5)), y0 = static_cast<int>(std::ceil(gy - 0.5 * size - 0.5));
    const int columns = std::min(x0 + size, targetWidth) - std::max(x0, 0), rows = std::min(y0 + size, targetHeight) - std::max(y0, 0);
    if (columns > 0 && rows > 0) fragments += static_cast<std::uint64_t>(columns) * rows;
  });
  return fragments;
}

// Float32 geometry and the driver's sub-pixel precision move a square's edge by a pixel where a centre lands within
// rounding of a pixel boundary (conformance_bounds.hpp): measured up to 1.2e-4 apart on llvmpipe (8 sub-pixel bits),
// 1.1e-3 on softpipe (4 bits, the least OpenGL ES 3.0.6 allows for SUBPIXEL_BITS): a position rounded to 2^-bits px flips an
// edge 16 times as often. The bound, 1e-3 at 8 bits or more and 2^-bits / 32 below (2e-3 at 4), stays under the
// 0.3–4 % by which the two clipping rules differ here, so it still tells them apart.
double splatCountTolerance() {
  GLint bits = 0;
  glGetIntegerv(GL_SUBPIXEL_BITS, &bits);
  return std::max(1e-3, std::ldexp(1.0, -std::max(bits, 0)) / 32.0);
}

TEST(WorkCounting, SplatFragmentsMatchTheRasterizedSquares) {
  if (!FragmentCounter::supported()) SOSVR_SKIP_UNLESS_REQUIRED("no GL_EXT_color_buffer_float with GL_EXT_float_blend");
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("study")), CpuReference::Keep);
  SosRenderer renderer(gpu);
  renderer.setCountWork(true);
  for (const Pose& pose : {poseLooking({0.08, -0.04, 0.05}, 0.7, 0.2), poseLooking({-0.1, 0.05, 0.0}, 2.5, -1.2)}) {
    for (const auto& [radius, density] : {std::pair{2, EdgeDensity::Downsampled}, std::pair{0, EdgeDensity::Downsampled},
                                         std::pair{2, EdgeDensity::Full}}) {
      RenderSettings s;
      s.closingRadius = radius;
      s.maxPointSize = 16;
      s.depthDownsample = 4;  // larger points: more of them reach past the target's edge
      s.edgeDensity = density;
      const EyeCamera eye = testEye(pose);
      const EyeStats stats = renderer.renderEye(eye, s);
      double dropped = 0.0, clipped = 0.0;
      for (int k : selectHypotheses(gpu.params(), eye.pose, s.hypotheses)) {
        const double far = farFieldDistance(gpu.params(), eye);
        dropped += static_cast<double>(cpuSplatFragments(gpu.quantizedReference(), k, eye, s, far, true));
        clipped += static_cast<double>(cpuSplatFragments(gpu.quantizedReference(), k, eye, s, far, false));
      }
      const double counted = static_cast<double>(stats.work.at(Stage::Splat).fragments);
      ASSERT_GT(dropped, 0.0);
      const double off = std::min(std::abs(counted / dropped - 1.0), std::abs(counted / clipped - 1.0));
      EXPECT_LT(off, splatCountTolerance()) << "radius " << radius << ", edges " << edgeDensityName(density) << ": counted " << counted << ", dropped " << dropped
                                           << ", clipped " << clipped;
      EXPECT_GT(stats.work.at(Stage::Splat).bytesWritten, 0u);
    }
  }
  EXPECT_NO_GL_ERROR();
}

TEST(WorkCounting, ClassesCoverEveryPixelOnceAndCountingChangesNoPixel) {
  if (!FragmentCounter::supported()) SOSVR_SKIP_UNLESS_REQUIRED("no GL_EXT_color_buffer_float with GL_EXT_float_blend");
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("outdoor")));
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(poseLooking({0.1, 0.02, 0.05}, 1.0, 0.3));
  const std::uint64_t pixels = static_cast<std::uint64_t>(eye.width) * eye.height;
  for (const bool classify : {true, false})
    for (const SplatTargets targets : {SplatTargets::Packed, SplatTargets::Sequential}) {
      RenderSettings s;
      s.classifyPixels = classify;
      s.splatTargets = targets;
      renderer.setCountWork(false);
      EXPECT_TRUE(renderer.renderEye(eye, s).work.empty());
      const ColorImage plain = renderer.readColor();
      renderer.setCountWork(true);
      const EyeStats stats = renderer.renderEye(eye, s);
      EXPECT_EQ(renderer.readColor().rgb, plain.rgb);
      const StageWork& merge = stats.work.at(Stage::Merge);
      EXPECT_EQ(merge.fragments, pixels) << "far-field and full classes together shade each pixel once";
      EXPECT_EQ(merge.draws, classify ? 2u : 1u);
      EXPECT_EQ(merge.vertices, 3 * merge.draws) << "one full-screen triangle per draw";
      // Each closing draws its mask over every pixel, then its reduce where the mask passed: never the sky's.
      const std::uint64_t closings = targets == SplatTargets::Packed ? 1 : 4;
      const StageWork& closing = stats.work.at(Stage::Closing);
      EXPECT_EQ(closing.draws, 2 * closings);
      EXPECT_GT(closing.fragments, closings * pixels);
      EXPECT_LT(closing.fragments, 2 * closings * pixels - pixels / 10) << "the far field is masked out";
      const DepthImage merged = renderer.readDistance();
      const auto finite = static_cast<std::uint64_t>(std::count_if(merged.values.begin(), merged.values.end(), [](float t) { return std::isfinite(t); }));
      EXPECT_GE(closing.fragments - closings * pixels, finite) << "a pixel with a distance was closed";
      RenderSettings unmasked = s;
      unmasked.maskClosing = false;
      const EyeStats whole = renderer.renderEye(eye, unmasked);
      EXPECT_EQ(whole.work.at(Stage::Closing).fragments, closings * pixels);
      EXPECT_EQ(whole.work.at(Stage::Closing).draws, closings);
      EXPECT_GE(stats.work.at(Stage::HoleFill).fragments, pixels);  // the composite, and the pyramid's levels
      EXPECT_EQ(stats.work.count(Stage::Resolve), 0u);              // unscaled: no resolve
    }
  RenderSettings scaled;
  scaled.eyeScale = 0.5;
  const EyeStats stats = renderer.renderEye(eye, scaled);
  EXPECT_EQ(stats.work.at(Stage::Resolve).fragments, pixels);
  EXPECT_EQ(stats.work.at(Stage::Merge).fragments, pixels / 4);
  EXPECT_NO_GL_ERROR();
}

// The splat's vertices are the point ids it submits: without culling every id of every tile that holds a finite
// sample (or, listed, every finite sample of those tiles), with it at least every finite sample that lands in the view
// (tile culling is conservative). Its points, those rasterized, are at least those in the view (the target adds a
// guard band) and at most the vertices.
TEST(WorkCounting, SplatVerticesAreTheIdsOfTheTilesItDraws) {
  if (!FragmentCounter::supported()) SOSVR_SKIP_UNLESS_REQUIRED("no GL_EXT_color_buffer_float with GL_EXT_float_blend");
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("study")), CpuReference::Keep);
  SosRenderer renderer(gpu);
  renderer.setCountWork(true);
  const EyeCamera eye = testEye(poseLooking({0.08, -0.04, 0.05}, 0.7, 0.2));
  for (const int factor : {1, 2})
    for (const bool lists : {false, true}) {
      const std::string what = "depth/" + std::to_string(factor) + (lists ? ", listed" : "");
      RenderSettings s;
      s.depthDownsample = factor;
      s.skipFarField = false;
      s.listFiniteSamples = lists;
      const std::vector<int> chosen = selectHypotheses(gpu.params(), eye.pose, s.hypotheses);
      std::uint64_t allIds = 0, inView = 0;
      for (int k : chosen) {
        const TileGrid& grid = gpu.panorama(k).tilesFor(factor);
        const SampleList* listed = lists ? gpu.finiteSamples(k, factor) : nullptr;
        if (listed) allIds += listed->tileStart.back();
        else
          for (const DepthTile& tile : grid.tiles)
            if (std::isfinite(tile.nearest)) allIds += kTileSize * kTileSize;
        const DepthImage& depth = gpu.quantizedReference().panoramas[static_cast<size_t>(k)].depth;
        const PanoramaGrid panorama{depth.width, depth.height};
        forEachSplatSample(depth, factor, s.edgeDensity, [&](int x, int y, int) {
          if (!std::isfinite(depth.at(x, y))) return;
          const auto p = eye.project(forwardMap(gpu.params(), kPanoramas[static_cast<size_t>(k)], panorama.azimuth(x + 0.5),
                                                panorama.elevation(y + 0.5), 1.0 / depth.at(x, y)));
          if (p && p->x >= 0.0 && p->y >= 0.0 && p->x <= eye.width && p->y <= eye.height) ++inView;
        });
      }
      s.cullTiles = false;
      EXPECT_EQ(renderer.renderEye(eye, s).work.at(Stage::Splat).vertices, allIds) << what;
      s.cullTiles = true;
      const StageWork splat = renderer.renderEye(eye, s).work.at(Stage::Splat);
      EXPECT_GE(splat.vertices, inView) << what;
      EXPECT_LE(splat.vertices, allIds) << what;
      EXPECT_GE(splat.points, inView) << what;
      EXPECT_LE(splat.points, splat.vertices) << what;
      ASSERT_GT(inView, 0u);
    }
  EXPECT_NO_GL_ERROR();
}

}  // namespace
}  // namespace sosvr::gles
