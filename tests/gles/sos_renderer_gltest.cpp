// The GLES renderer against the double-precision CPU reference and against ray-traced ground truth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "scratch_folder.hpp"
#include "gles/render_fixture.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/panorama_sampling.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/render/reference_renderer.hpp"
#include "sosvr/gles/conformance_bounds.hpp"
#include "sosvr/gles/fragment_counter.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "test_numbers.hpp"

namespace sosvr::gles {
namespace {

using test::poseLooking;
using test::testEye;
using test::kPi;

struct Rendered {
  ColorImage color;
  DepthImage distance;
  std::vector<std::uint8_t> holes;
  EyeStats stats;
};

Rendered render(SosRenderer& renderer, const EyeCamera& eye, const RenderSettings& s) {
  Rendered r;
  r.stats = renderer.renderEye(eye, s);
  r.color = renderer.readColor();
  r.distance = renderer.readDistance();
  r.holes = renderer.readHoles();
  EXPECT_NO_GL_ERROR();
  return r;
}

// Bounds against the CPU reference and ground truth, shared with `sosvr selftest`: conformance_bounds.hpp says why.
using conformance::kGlVersusReferenceDb;

TEST(SosRenderer, MatchesTheCpuReferenceForEveryKnob) {
  const Scene scene = makeBuiltinScene("study");
  const SosDataset dataset = test::traceTestDataset(scene);
  const GpuSosDataset gpu(dataset, CpuReference::Keep);
  SosRenderer renderer(gpu);
  std::vector<std::pair<const char*, RenderSettings>> variants;
  RenderSettings s;
  variants.emplace_back("default", s);
  s.binning = Binning::Integer;
  variants.emplace_back("integer binning", s);
  s = {};
  s.depthDownsample = 2;
  s.closingRadius = 3;
  variants.emplace_back("depth/2 closing 3", s);
  s.edgeDensity = EdgeDensity::Full;
  variants.emplace_back("depth/2 closing 3, full edges", s);
  s = {};
  s.depthDownsample = 4;
  s.edgeDensity = EdgeDensity::Full;
  s.binning = Binning::Integer;
  variants.emplace_back("depth/4, full edges, integer binning", s);
  s = {};
  s.depthDownsample = 8;
  s.binning = Binning::Integer;
  s.closingRadius = 1;
  variants.emplace_back("depth/8, integer binning, closing 1", s);
  s.edgeDensity = EdgeDensity::Full;
  variants.emplace_back("depth/8, full edges, integer binning, closing 1", s);
  s = {};
  s.filter = LookupFilter::Nearest;
  s.hypotheses = 1;
  variants.emplace_back("nearest, 1 hypothesis", s);
  s = {};
  s.filter = LookupFilter::Bilinear;
  s.hypotheses = 2;
  s.eyeScale = 0.5;
  variants.emplace_back("bilinear, 2 hypotheses, eye scale 0.5", s);
  s = {};
  s.splatTargets = SplatTargets::Packed;
  variants.emplace_back("packed splat targets", s);
  s.binning = Binning::Integer;
  variants.emplace_back("packed splat targets, integer binning", s);
  s = {};
  s.targetPrecision = TargetPrecision::Half;
  variants.emplace_back("half targets, sequential", s);
  s.splatTargets = SplatTargets::Packed;
  variants.emplace_back("half targets, packed", s);
  s.splatTargets = SplatTargets::Sequential;
  s.holeFillFrom = HoleFillFrom::Background;  // the pyramid's distances in half floats whatever the targets
  variants.emplace_back("half targets, sequential, holes filled from the background", s);
  const EyeCamera eye = testEye(poseLooking({0.08, -0.04, 0.05}, 0.7, 0.2));
  for (const auto& [name, settings] : variants) {
    const Rendered gl = render(renderer, eye, settings);
    const RenderedEye cpu = renderReference(gpu.quantizedReference(), eye, settings);
    // The GL output is resampled to the output size; compare at the internal size only when equal.
    if (settings.eyeScale == 1.0) {
      EXPECT_GT(psnr(gl.color, cpu.color), kGlVersusReferenceDb) << name;
    }
    EXPECT_NEAR(gl.stats.holeFraction, cpu.holeFraction, conformance::kHoleFractionTolerance) << name;
    EXPECT_GT(conformance::distanceAgreement(gl.distance, cpu.distance), conformance::kDistanceAgreement) << name;
  }
}

// Every built-in scene from random eye poses in the viewing volume, at the per-scene bounds of conformance_bounds.hpp.
TEST(SosRenderer, AgreesWithGroundTruthForEveryBuiltinScene) {
  for (const auto& info : builtinScenes()) {
    const std::string name(info.name);
    const Scene scene = makeBuiltinScene(name);
    const GpuSosDataset gpu(test::traceTestDataset(scene));
    SosRenderer renderer(gpu);
    double meanPsnr = 0.0, meanHoles = 0.0;
    const auto poses = randomViewpoints(conformance::kTruthViews, conformance::kTruthSeed, SosParams{}, ViewpointRegion::Volume);
    for (const Pose& p : poses) {
      const EyeCamera eye = testEye(p);
      const Rendered gl = render(renderer, eye, RenderSettings{});
      const EyeView truth = traceEyeView(scene, eye, test::traceOptions(2));
      meanPsnr += psnr(gl.color, truth.color) / poses.size();
      meanHoles += gl.stats.holeFraction / poses.size();
    }
    std::printf("[ %s ] mean PSNR %.2f dB, mean holes %.4f%%\n", name.c_str(), meanPsnr, 100.0 * meanHoles);
    EXPECT_GT(meanPsnr, conformance::minMeanTruthPsnr().at(name)) << name;
    EXPECT_LT(meanHoles, conformance::maxMeanTruthHoles(name)) << name;
  }
}

// A hole is a pixel whose scene point (or, for the far field, direction) no panorama recorded.
TEST(SosRenderer, HolesAreOnlyWhereNoPanoramaRecordedTheScene) {
  const Scene scene = makeBuiltinScene("study");
  const SosDataset dataset = test::traceTestDataset(scene);
  const GpuSosDataset gpu(dataset);
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(Pose{}, 256);
  RenderSettings s;
  s.holeFill = false;
  const Rendered gl = render(renderer, eye, s);
  const EyeView truth = traceEyeView(scene, eye, test::traceOptions(1));
  const PanoramaGrid grid{dataset.depthWidth(), dataset.depthHeight()};
  int holes = 0, explained = 0;
  for (int v = 0; v < eye.height; ++v) {
    for (int u = 0; u < eye.width; ++u) {
      if (!gl.holes[static_cast<size_t>(v) * eye.width + u]) continue;
      ++holes;
      const glm::dvec3 ray = eye.pixelRay(u, v);
      const double d = truth.distance.at(u, v);
      bool recorded = false;
      for (size_t k = 0; k < 4; ++k) {
        const auto& depth = dataset.panoramas[k].depth;
        if (std::isinf(d)) {  // far field: recorded where the panorama's ray in this direction reaches infinity
          const double az = std::atan2(ray.x, -ray.z), el = std::atan2(ray.y, std::hypot(ray.x, ray.z));
          recorded = recorded || std::isinf(nearestDepth(depth, grid.columnOf(az), grid.rowOf(el)));
        } else {
          const auto sample = inverseMap(dataset.manifest.params, kPanoramas[k], HomogeneousPoint::finite(eye.pose.position + d * ray));
          const double stored = nearestDepth(depth, grid.columnOf(sample->azimuth), grid.rowOf(sample->elevation));
          recorded = recorded || std::abs(stored * sample->inverseDepth - 1.0) < 0.02;
        }
      }
      explained += !recorded;
    }
  }
  std::printf("[ study from the centre ] %d holes, %d of them unrecorded by every panorama\n", holes, explained);
  EXPECT_GT(holes, 0);  // the scene does have such gaps
  // A pixel at the edge of a gap can be recorded in a texel neighbouring the nearest one: allow 5% of boundary cases.
  EXPECT_GE(explained, holes * 95 / 100);
}

// --hole-fill-from background: the GL fill against the CPU reference's over the pixels both leave as holes, from eyes
// outside the viewing volume where disocclusions beside study's cubes leave 1-2% of the eye holes. Measured (holes
// only): GL against CPU 41-58 dB for either source, against the other source's CPU fill 16-24 dB. (What it gains
// against the truth is eval's to measure: at these sizes and eyes, pooled over the six, the background fill is
// 0.2 dB further from it at eye scale 1 and level at 3, per eye -0.9 to +0.7 dB, a hole's truth here being mostly
// a star field that neither source can know; see README "Accuracy".)
TEST(SosRenderer, BackgroundHoleFillMatchesTheCpuReference) {
  const Scene scene = makeBuiltinScene("study");
  const SosDataset dataset = test::traceTestDataset(scene);
  const GpuSosDataset gpu(dataset, CpuReference::Keep);
  SosRenderer renderer(gpu);
  RenderSettings all, background;
  background.holeFillFrom = HoleFillFrom::Background;
  for (int k = 0; k < 6; ++k) {
    const double around = 2.0 * kPi * k / 6.0;
    const EyeCamera eye = testEye(poseLooking({0.5 * std::sin(around), 0.08 * (k % 3 - 1), 0.5 * std::cos(around)},
                                              around + 2.4, 0.15 * (k % 2) - 0.05), 128);
    const Rendered glAll = render(renderer, eye, all), glBackground = render(renderer, eye, background);
    const RenderedEye cpuAll = renderReference(gpu.quantizedReference(), eye, all);
    const RenderedEye cpuBackground = renderReference(gpu.quantizedReference(), eye, background);
    std::vector<std::uint8_t> notHole(glAll.holes.size());  // psnr's mask leaves out the pixels it marks
    size_t holes = 0;
    for (size_t i = 0; i < notHole.size(); ++i) {
      notHole[i] = !(glAll.holes[i] && cpuAll.holes[i]);
      holes += !notHole[i];
    }
    const double sameAll = psnr(glAll.color, cpuAll.color, &notHole);
    const double sameBackground = psnr(glBackground.color, cpuBackground.color, &notHole);
    const double other = psnr(glBackground.color, cpuAll.color, &notHole);
    std::printf("[ eye %d, %.2f%% holes ] GL against CPU: all %.2f dB, background %.2f dB (against all %.2f)\n", k,
                100.0 * holes / notHole.size(), sameAll, sameBackground, other);
    EXPECT_GT(holes, notHole.size() / 200) << "eye " << k;
    EXPECT_GT(sameAll, kGlVersusReferenceDb) << "eye " << k;
    EXPECT_GT(sameBackground, kGlVersusReferenceDb) << "eye " << k;
    EXPECT_GT(sameBackground, other + 6.0) << "eye " << k;  // it is the background fill that agrees
    EXPECT_EQ(glBackground.holes, glAll.holes) << "eye " << k;  // the source changes what fills a hole, not where
    EXPECT_NO_GL_ERROR();
  }
}

TEST(SosRenderer, AnEyeAtTheVantagePointOfADegenerateSosSeesThatPanorama) {
  // With ρ = 0 every ray of the top panoramas starts at (0, λ, 0): an eye there has no parallax to correct, so the
  // render differs from ground truth only by resampling (bicubic from a panorama as dense as the eye). Measured
  // 27.4 dB against 27.5 dB for a looking-forward eye of the full rig at its best; bound 26 dB.
  SosParams params;
  params.radius = 0.0;
  const Scene scene = makeBuiltinScene("room");
  const GpuSosDataset gpu(test::traceTestDataset(scene, params));
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(poseLooking({0.0, params.halfHeight, 0.0}, 0.4, -0.2));
  const Rendered gl = render(renderer, eye, RenderSettings{});
  const EyeView truth = traceEyeView(scene, eye, test::traceOptions(2));
  EXPECT_GT(psnr(gl.color, truth.color), 26.0);
  EXPECT_EQ(gl.stats.holeFraction, 0.0);
}

TEST(SosRenderer, ForegroundOccludesBackgroundAtDepthEdges) {
  // Merged distance against the true distance: where the truth is a foreground cube, the render must not show the
  // farther background (a closing that mixed depths would). Pixels within two of a depth edge are left out.
  const Scene scene = makeBuiltinScene("study");
  const GpuSosDataset gpu(test::traceTestDataset(scene));
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(poseLooking({-0.1, 0.05, 0.08}, -0.5, 0.1), 160);
  const Rendered gl = render(renderer, eye, RenderSettings{});
  const EyeView truth = traceEyeView(scene, eye, test::traceOptions(1));
  int interior = 0, right = 0, behind = 0;
  for (int v = 2; v < eye.height - 2; ++v) {
    for (int u = 2; u < eye.width - 2; ++u) {
      const float d = truth.distance.at(u, v);
      if (!std::isfinite(d)) continue;
      bool edge = false;
      for (int dv = -2; dv <= 2; ++dv)
        for (int du = -2; du <= 2; ++du) edge = edge || std::abs(truth.distance.at(u + du, v + dv) - d) > 0.05f * d;
      if (edge) continue;
      ++interior;
      const float got = gl.distance.at(u, v);
      right += std::abs(got - d) < 0.03f * d;
      behind += got > 1.05f * d;
    }
  }
  ASSERT_GT(interior, 2000);
  // A splat carries its centre's distance over its whole footprint, so on faces seen obliquely the merged distance
  // strays a few percent (measured: 98% within 2%, 99% within 3%); showing the background would be 5% or more.
  EXPECT_GT(right, interior * 0.985);
  EXPECT_LT(behind, interior * 0.002);
}

TEST(SosRenderer, StarsAtInfinityLandByDirectionForAnyEyePosition) {
  Scene stars;
  stars.name = "stars";
  stars.build();
  const GpuSosDataset gpu(test::traceTestDataset(stars));
  SosRenderer renderer(gpu);
  // Inside the volume and well outside it: infinity has no parallax, so the image must not change at all.
  std::vector<ColorImage> images;
  for (const glm::dvec3& position : {glm::dvec3(0.0), glm::dvec3(0.15, -0.08, 0.1), glm::dvec3(3.0, 2.0, -5.0)}) {
    const EyeCamera eye = testEye(poseLooking(position, 2.0, 0.5));
    const Rendered gl = render(renderer, eye, RenderSettings{});
    EXPECT_EQ(gl.stats.holeFraction, 0.0);
    for (float d : gl.distance.values) EXPECT_TRUE(std::isinf(d));
    // Stars are narrower than a pixel at this density, so resampling limits the match: measured 22.7 dB.
    EXPECT_GT(psnr(gl.color, traceEyeView(stars, eye, test::traceOptions(2)).color), 21.0);
    images.push_back(gl.color);
  }
  // Identical up to the last bit of the 8-bit output: the softmax weights change with the eye position, but they
  // blend four identical far-field colours, so only float rounding can move a channel across a code boundary.
  for (size_t k = 1; k < images.size(); ++k) {
    float worst = 0.0f;
    for (size_t i = 0; i < images[0].rgb.size(); ++i)
      worst = std::max(worst, std::abs(linearToSrgb(images[0].rgb[i]) - linearToSrgb(images[k].rgb[i])));
    EXPECT_LE(worst, 1.01f / 255.0f);
  }
}

TEST(SosRenderer, NoCracksOrRingingAtThePolesOrAcrossTheSeam) {
  // The room is closed: every direction has geometry, so any hole is a crack. Straight up, straight down and looking
  // backwards (the θ = ±π seam runs through the image centre) must be as good as looking forward.
  const Scene scene = makeBuiltinScene("room");
  const GpuSosDataset gpu(test::traceTestDataset(scene));
  SosRenderer renderer(gpu);
  auto quality = [&](const Pose& pose) {
    const EyeCamera eye = testEye(pose);
    const Rendered gl = render(renderer, eye, RenderSettings{});
    EXPECT_EQ(gl.stats.holeFraction, 0.0);
    return psnr(gl.color, traceEyeView(scene, eye, test::traceOptions(2)).color);
  };
  const glm::dvec3 p(0.05, 0.02, -0.03);
  const double forward = quality(poseLooking(p, 0.0, 0.0));
  const double up = quality(poseLooking(p, 0.3, kPi / 2));
  const double down = quality(poseLooking(p, -0.3, -kPi / 2));
  const double back = quality(poseLooking(p, kPi, 0.0));
  std::printf("[ room ] forward %.2f, up %.2f, down %.2f, back %.2f dB\n", forward, up, down, back);
  for (double q : {up, down, back}) EXPECT_GT(q, std::min(forward, 30.0) - 3.0);
}

TEST(SosRenderer, SoftmaxBlendIsCloserToTheSpecularTruthThanNearestOnly) {
  const Scene scene = makeBuiltinScene("specular");
  const GpuSosDataset gpu(test::traceTestDataset(scene));
  SosRenderer renderer(gpu);
  double gain = 0.0;
  const std::vector<Pose> poses = {poseLooking({0.12, 0.05, 0.0}, 0.0, -0.2), poseLooking({-0.1, -0.05, 0.1}, 0.1, -0.25),
                                   poseLooking({0.0, 0.08, -0.1}, -0.1, -0.2)};
  for (const Pose& p : poses) {
    const EyeCamera eye = testEye(p);
    const EyeView truth = traceEyeView(scene, eye, test::traceOptions(2));
    // Only the shiny sphere (the object within 1.6 m straight ahead) counts.
    std::vector<std::uint8_t> outside(truth.distance.values.size());
    for (size_t i = 0; i < outside.size(); ++i) outside[i] = !(truth.distance.values[i] < 1.6f);
    RenderSettings softmax;
    RenderSettings nearest;
    nearest.beta = 1e4;  // the nearest vantage point takes all the weight
    const double a = psnr(render(renderer, eye, softmax).color, truth.color, &outside);
    const double b = psnr(render(renderer, eye, nearest).color, truth.color, &outside);
    std::printf("[ specular ] softmax %.2f dB, nearest only %.2f dB\n", a, b);
    EXPECT_GT(a - b, 0.1) << "every view gains (measured 0.23-0.45 dB on llvmpipe and softpipe)";
    gain += (a - b) / poses.size();
  }
  // Measured 0.35 dB on llvmpipe and on softpipe; a blend that helped only by chance would not clear 0.2 dB.
  EXPECT_GT(gain, 0.2);
}

TEST(SosRenderer, CullingTilesChangesNoPixel) {
  const Scene scene = makeBuiltinScene("outdoor");
  const GpuSosDataset gpu(test::traceTestDataset(scene));
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(poseLooking({0.1, 0.0, 0.05}, 1.0, 0.1));
  RenderSettings culled, everything;
  everything.cullTiles = false;
  const Rendered a = render(renderer, eye, culled);
  const Rendered b = render(renderer, eye, everything);
  EXPECT_GT(a.stats.tilesCulled, 0);
  EXPECT_LT(a.stats.tilesDrawn, b.stats.tilesDrawn);
  EXPECT_EQ(a.color.rgb, b.color.rgb);
  EXPECT_EQ(a.distance.values, b.distance.values);
}

// A command prints the dataset's GPU memory before its first frame: prepare builds the sample lists that frame would
// (finite samples, or the edge split's two lists), so the figure is what the frames hold, and a frame adds nothing.
TEST(SosRenderer, PrepareBuildsTheListsTheFirstFrameWould) {
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("study")));  // stars between the cubes: lists
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(poseLooking({0.05, 0.03, -0.04}, 0.4, 0.2));
  RenderSettings finite, split;
  split.depthDownsample = 2;
  split.edgeDensity = EdgeDensity::Full;
  for (const RenderSettings& s : {finite, split}) {
    const std::size_t before = gpu.memoryBytes();
    renderer.prepare(s);
    const std::size_t prepared = gpu.memoryBytes();
    EXPECT_GT(prepared, before) << "depth/" << s.depthDownsample;
    renderer.renderEye(eye, s);
    EXPECT_EQ(gpu.memoryBytes(), prepared) << "depth/" << s.depthDownsample;
  }
}

TEST(SosRenderer, FiniteSampleListsChangeNoPixel) {
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("study")));  // stars at infinity between the cubes
  SosRenderer renderer(gpu);
  renderer.setCountWork(FragmentCounter::supported());
  for (const int factor : {1, 4}) {
    bool listed = false;
    for (int k = 0; k < 4; ++k) listed = listed || gpu.finiteSamples(k, factor) != nullptr;
    EXPECT_TRUE(listed) << "depth/" << factor << ": the study's panoramas mix finite and infinite samples";
    const EyeCamera eye = testEye(poseLooking({0.05, 0.03, -0.04}, 0.4, 0.2));
    RenderSettings lists, every;
    lists.depthDownsample = every.depthDownsample = factor;
    every.listFiniteSamples = false;
    const Rendered a = render(renderer, eye, lists);
    const Rendered b = render(renderer, eye, every);
    EXPECT_EQ(a.color.rgb, b.color.rgb) << "depth/" << factor;
    EXPECT_EQ(a.distance.values, b.distance.values) << "depth/" << factor;
    if (!FragmentCounter::supported()) continue;
    const StageWork& listedWork = a.stats.work.at(Stage::Splat);
    const StageWork& everyWork = b.stats.work.at(Stage::Splat);
    EXPECT_LT(listedWork.vertices, everyWork.vertices) << "depth/" << factor;
    EXPECT_EQ(listedWork.points, everyWork.points) << "depth/" << factor << ": the same points rasterized";
    EXPECT_EQ(listedWork.fragments, everyWork.fragments) << "depth/" << factor;
  }
  // Where every sample is finite a list would skip nothing, and none is made.
  const GpuSosDataset room(test::traceTestDataset(makeBuiltinScene("room")));
  for (int k = 0; k < 4; ++k) EXPECT_EQ(room.finiteSamples(k, 1), nullptr);
}

// Largest difference of two renders' colour (linear, per channel) and of their finite distances (relative), and
// whether both mark the same pixels as holes and as far field.
struct Difference {
  float color = 0.0f, distance = 0.0f;
  bool sameHoles = true, sameFarField = true;
};

Difference difference(const Rendered& a, const Rendered& b) {
  Difference d;
  for (size_t i = 0; i < a.color.rgb.size(); ++i) d.color = std::max(d.color, std::abs(a.color.rgb[i] - b.color.rgb[i]));
  for (size_t i = 0; i < a.distance.values.size(); ++i) {
    const float x = a.distance.values[i], y = b.distance.values[i];
    if (std::isinf(x) != std::isinf(y)) d.sameFarField = false;
    else if (!std::isinf(x)) d.distance = std::max(d.distance, std::abs(x - y) / y);
  }
  d.sameHoles = a.holes == b.holes;
  return d;
}

// The merge's pixel classes (far field alone, the rest in full) are an exact optimisation: every pixel is merged by
// exactly one class, with what the whole merge computes. A pixel no class drew would keep the merge target's last
// contents; one drawn by the wrong class would lose its finite hypotheses. Colour within one sRGB code.
TEST(SosRenderer, PixelClassesChangeNoPixel) {
  const Scene scene = makeBuiltinScene("study");
  const GpuSosDataset gpu(test::traceTestDataset(scene));
  SosRenderer renderer(gpu);
  for (const Pose& pose : {poseLooking({0.08, -0.04, 0.05}, 0.7, 0.2), poseLooking({-0.1, 0.05, 0.0}, 2.5, -0.6)}) {
    RenderSettings classified, whole;
    whole.classifyPixels = false;
    for (int hypotheses : {4, 1}) {
      classified.hypotheses = whole.hypotheses = hypotheses;
      const Rendered a = render(renderer, testEye(pose), classified);
      const Rendered b = render(renderer, testEye(pose), whole);
      const Difference d = difference(a, b);
      EXPECT_TRUE(d.sameHoles) << hypotheses;
      EXPECT_TRUE(d.sameFarField) << hypotheses;
      EXPECT_EQ(d.distance, 0.0f) << hypotheses;
      EXPECT_LE(d.color, 1.0f / 255.0f) << hypotheses;
    }
  }
}

// The closing's mask is an exact optimisation: a pixel whose shared texel holds no distance closes to none, so the
// reduce, drawn only where the mask passes, writes the same hypotheses. The few pixels it shades that still close
// to none get the full merge instead of the far-field program (the same computation), so colour within one sRGB
// code. Every way the mask's texel moves: both binnings, radii 1-3 (radius 0 at half binning has no shared texel
// and is drawn unmasked), packed and sequential targets.
TEST(SosRenderer, ClosingMaskChangesNoPixel) {
  const Scene scene = makeBuiltinScene("outdoor");
  const GpuSosDataset gpu(test::traceTestDataset(scene));
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(poseLooking({0.1, 0.02, 0.05}, 1.0, 0.3));
  for (const SplatTargets targets : {SplatTargets::Packed, SplatTargets::Sequential})
    for (const Binning binning : {Binning::Half, Binning::Integer})
      for (int radius : {2, 1, 3, 0}) {
        RenderSettings masked, whole;
        masked.splatTargets = whole.splatTargets = targets;
        masked.binning = whole.binning = binning;
        masked.closingRadius = whole.closingRadius = radius;
        whole.maskClosing = false;
        const std::string what = std::string(splatTargetsName(targets)) + ", " + std::string(binningName(binning)) + ", radius " +
                                 std::to_string(radius);
        const Difference d = difference(render(renderer, eye, masked), render(renderer, eye, whole));
        EXPECT_TRUE(d.sameHoles) << what;
        EXPECT_TRUE(d.sameFarField) << what;
        EXPECT_EQ(d.distance, 0.0f) << what;
        EXPECT_LE(d.color, 1.0f / 255.0f) << what;
      }
}

// Packed and sequential splat targets compute the same closed distances: the sequential one keeps them in a float32
// depth buffer as t / (t + 1), good to about 1e-7 (1 + t) relative (the scene lies within 50 m), so merged distances
// agree to 1e-5 and the colour to two sRGB codes. Measured: distances 1.5e-6 apart on llvmpipe and softpipe alike;
// colour 0.41 codes on llvmpipe and 1.35 on softpipe at radius 3 (0 at radii 0 and 2) from those same distances, where
// a pixel whose blend sits between two codes rounds either way.
TEST(SosRenderer, SequentialSplatTargetsMatchPackedOnes) {
  const Scene scene = makeBuiltinScene("outdoor");
  const GpuSosDataset gpu(test::traceTestDataset(scene));
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(poseLooking({0.1, 0.02, 0.05}, 1.0, 0.1));
  for (int radius : {2, 0, 3}) {
    RenderSettings packed, sequential;
    packed.closingRadius = sequential.closingRadius = radius;
    packed.splatTargets = SplatTargets::Packed;
    sequential.splatTargets = SplatTargets::Sequential;
    const Rendered a = render(renderer, eye, packed);
    const std::size_t packedBytes = renderer.targetMemoryBytes();
    const Rendered b = render(renderer, eye, sequential);
    const Difference d = difference(a, b);
    std::printf("[ radius %d ] packed against sequential: distances %.3g apart, colour %.2f codes\n", radius, d.distance, 255.0 * d.color);
    EXPECT_TRUE(d.sameHoles) << radius;
    EXPECT_TRUE(d.sameFarField) << radius;
    EXPECT_LT(d.distance, 1e-5f) << radius;
    EXPECT_LE(d.color, 2.0f / 255.0f) << radius;
    // One binned RGBA32F target fewer.
    EXPECT_LT(renderer.targetMemoryBytes(), packedBytes) << radius;
  }
}

// Half targets keep distances to half-float precision (11 significant bits: 4.9e-4 of the distance at worst) and the
// 16-bit depth buffer's: one step of t / (t + 1) is 7.9e-4 of t at the scene's 50 m, and OpenGL ES 3.0.6 section
// 2.1.6.2 lets a driver round to either neighbouring step (nearest preferred), so a step, not half of one, is the
// bound's share. Merged distances agree with float targets to 1.3e-3 (measured 9.6e-4 packed and 1.0e-3 sequential
// on llvmpipe, 1.1e-3 sequential on softpipe) and the colour to three sRGB codes (measured 2.2 on both: the
// view-dependent blend's weights move with the distances); holes and
// the far field are the same. Packed, the render targets take at most 60% of the memory (the binned RGBA target and
// depth buffer halve); sequential, less than 75% (its binned target is the depth buffer alone).
TEST(SosRenderer, HalfTargetsMatchFloatOnesToHalfPrecision) {
  const Scene scene = makeBuiltinScene("outdoor");
  const GpuSosDataset gpu(test::traceTestDataset(scene));
  SosRenderer renderer(gpu);
  const EyeCamera eye = testEye(poseLooking({0.1, 0.02, 0.05}, 1.0, 0.1));
  for (const SplatTargets targets : {SplatTargets::Packed, SplatTargets::Sequential}) {
    RenderSettings full, half;
    full.splatTargets = half.splatTargets = targets;
    half.targetPrecision = TargetPrecision::Half;
    const Rendered a = render(renderer, eye, full);
    const std::size_t fullBytes = renderer.targetMemoryBytes();
    const Rendered b = render(renderer, eye, half);
    const Difference d = difference(a, b);
    const char* name = targets == SplatTargets::Packed ? "packed" : "sequential";
    std::printf("[ %s ] half against float targets: distances %.3g apart, colour %.2f codes\n", name, d.distance, 255.0 * d.color);
    EXPECT_TRUE(d.sameHoles) << name;
    EXPECT_TRUE(d.sameFarField) << name;
    EXPECT_LT(d.distance, 1.3e-3f) << name;
    EXPECT_LE(d.color, 3.0f / 255.0f) << name;
    const double share = static_cast<double>(renderer.targetMemoryBytes()) / static_cast<double>(fullBytes);
    EXPECT_LE(share, targets == SplatTargets::Packed ? 0.6 : 0.75) << name;
  }
}

// Edge density full splats the blocks at depth edges at every texel: silhouettes (where the far field meets a surface)
// stay where the full splat puts them, and the view comes much closer to the full splat's than uniform downsampling
// does, for fewer splat fragments than the full splat. Measured at the test's sizes (panorama texels of 0.7°, where most
// blocks of a cluttered scene hold an edge): 59–78 dB against the full splat with no far-field pixel changed, where
// uniform downsampling gives 21–42 dB and up to 1534 changes; 79–97% of its fragments.
TEST(SosRenderer, FullEdgeDensityKeepsTheFullSplatsSilhouettes) {
  for (const char* name : {"study", "room", "outdoor"}) {
    const Scene scene = makeBuiltinScene(name);
    const GpuSosDataset gpu(test::traceTestDataset(scene));
    SosRenderer renderer(gpu);
    renderer.setCountWork(true);
    const EyeCamera eye = testEye(poseLooking({0.08, -0.04, 0.05}, 0.7, 0.2));
    const Rendered full = render(renderer, eye, RenderSettings{});
    const std::uint64_t fullFragments = full.stats.work.at(Stage::Splat).fragments;
    for (int factor : {2, 4}) {
      RenderSettings uniform, split;
      uniform.depthDownsample = split.depthDownsample = factor;
      split.edgeDensity = EdgeDensity::Full;
      const Rendered a = render(renderer, eye, uniform);
      const Rendered b = render(renderer, eye, split);
      auto farFieldChanges = [&](const Rendered& r) {
        int n = 0;
        for (size_t i = 0; i < r.distance.values.size(); ++i) n += std::isinf(r.distance.values[i]) != std::isinf(full.distance.values[i]);
        return n;
      };
      const double uniformDb = psnr(a.color, full.color), splitDb = psnr(b.color, full.color);
      const std::uint64_t splitFragments = b.stats.work.at(Stage::Splat).fragments;
      std::printf("[ %s depth/%d ] against the full splat: uniform %.2f dB, %d far-field changes; full edges %.2f dB, %d; "
                  "splat fragments %.2f of the full splat's\n",
                  name, factor, uniformDb, farFieldChanges(a), splitDb, farFieldChanges(b),
                  static_cast<double>(splitFragments) / static_cast<double>(fullFragments));
      EXPECT_GT(splitDb, std::max(uniformDb + 15.0, 50.0)) << name << " depth/" << factor;
      EXPECT_LE(farFieldChanges(b), 2) << name << " depth/" << factor;
      EXPECT_LT(splitFragments, fullFragments) << name << " depth/" << factor;
    }
  }
}

// The CPU copy of the uploaded colour is for the tests that compare with the CPU reference; a renderer's dataset does
// without it (403 MB for a 4096x2048 SOS), uploads the same textures and renders the same pixels.
TEST(GpuSosDataset, KeepsItsCpuReferenceOnlyWhenAsked) {
  const SosDataset dataset = test::traceTestDataset(makeBuiltinScene("room"));
  const GpuSosDataset lean(dataset), kept(dataset, CpuReference::Keep);
  EXPECT_THROW(lean.quantizedReference(), Error);
  const ColorImage& reference = kept.quantizedReference().panoramas[2].color;
  ASSERT_EQ(reference.width, dataset.panoramas[2].color.width);
  for (size_t i = 0; i < reference.rgb.size(); i += 997)
    EXPECT_EQ(reference.rgb[i], srgb8ToLinear(linearToSrgb8(dataset.panoramas[2].color.rgb[i])));
  const EyeCamera eye = testEye(poseLooking({0.05, 0.02, -0.03}, 0.8, 0.1));
  SosRenderer leanRenderer(lean), keptRenderer(kept);
  const Rendered a = render(leanRenderer, eye, RenderSettings{}), b = render(keptRenderer, eye, RenderSettings{});
  EXPECT_EQ(a.color.rgb, b.color.rgb);
  EXPECT_EQ(a.distance.values, b.distance.values);
}

TEST(SosRenderer, RejectsSizesBeyondTheViewportAndInvalidKnobs) {
  Scene stars;
  stars.build();
  const GpuSosDataset gpu(traceSos(stars, SosParams{}, 64, 32, test::traceOptions(1)));
  SosRenderer renderer(gpu);
  GLint maxViewport[2];
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  EyeCamera eye = testEye(Pose{});
  eye.width = maxViewport[0];  // half-pixel binning doubles it
  EXPECT_THROW(renderer.renderEye(eye, RenderSettings{}), Error);
  RenderSettings bad;
  bad.depthDownsample = 3;
  EXPECT_THROW(renderer.renderEye(testEye(Pose{}), bad), Error);
  bad = {};
  bad.eyeScale = 0.0;
  EXPECT_THROW(renderer.renderEye(testEye(Pose{}), bad), Error);
  EXPECT_NO_THROW(renderer.renderEye(testEye(Pose{}), RenderSettings{}));
  EXPECT_NO_GL_ERROR();
}

// Construction compiles the programs the expected settings use and no others (start-up time): a broken resolve shader
// (SOSVR_SHADER_DIR) stops only a renderer that expects a scaled eye, and the other fails on its first scaled frame.
TEST(SosRenderer, CompilesOnlyTheProgramsItsSettingsUse) {
  Scene stars;
  stars.build();
  const GpuSosDataset gpu(traceSos(stars, SosParams{}, 64, 32, test::traceOptions(1)));
  const test::ScratchFolder scratch;
  std::ofstream(scratch.path() / "resolve.frag") << "out vec4 oColor;\nvoid main() { oColor = broken; }\n";
  ::setenv("SOSVR_SHADER_DIR", scratch.path().c_str(), 1);
  RenderSettings scaled;
  scaled.eyeScale = 0.5;
  EXPECT_THROW(SosRenderer(gpu, scaled), GlError);
  SosRenderer unscaled(gpu);
  EXPECT_NO_THROW(unscaled.renderEye(testEye(Pose{}), RenderSettings{}));
  EXPECT_THROW(unscaled.renderEye(testEye(Pose{}), scaled), GlError);
  ::unsetenv("SOSVR_SHADER_DIR");
  EXPECT_NO_THROW(unscaled.renderEye(testEye(Pose{}), scaled));
  takeGlErrors();
}

}  // namespace
}  // namespace sosvr::gles
