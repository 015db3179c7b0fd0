// Supersampling (eye scale 2, 3, 4): the GL resolve against the CPU reference reduced by its C++ twin, and what it
// buys against ray-traced ground truth at object boundaries.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "gles/render_fixture.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/render/reference_renderer.hpp"
#include "sosvr/core/render/supersampling.hpp"
#include "sosvr/gles/conformance_bounds.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/view_evaluation.hpp"

namespace sosvr::gles {
namespace {

using test::testEye;

// As the unscaled renderer against the reference (sos_renderer_gltest.cpp: 45–59 dB measured, bound 40 dB); a pixel
// whose neighbouring distances step within float rounding of kSilhouetteStep may take the box on one side and the centre on
// the other. Measured here: 54.5–56.6 dB at factors 2 and 3 with 0.8–1.9% holes; holes filled at the internal size
// instead of the output's would score 30.7–32.4 dB.
using conformance::kGlVersusReferenceDb;  // conformance_bounds.hpp

TEST(Supersampling, MatchesTheCpuReferenceReduced) {
  const Scene scene = makeBuiltinScene("study");
  const GpuSosDataset gpu(test::traceTestDataset(scene), CpuReference::Keep);
  SosRenderer renderer(gpu);
  // Inside the viewing volume, and outside it where disocclusions leave holes for the fill at the output size.
  const std::pair<Pose, double> poses[] = {{Pose{{0.06, -0.03, 0.04}, glm::angleAxis(0.6, glm::dvec3(0, 1, 0))}, 0.0},
                                           {Pose{{0.45, 0.05, 0.3}, glm::angleAxis(-0.9, glm::dvec3(0, 1, 0))}, 0.005}};
  for (const auto& [pose, minHoles] : poses)
    for (const int factor : {2, 3})
      for (const HoleFillFrom from : {HoleFillFrom::All, HoleFillFrom::Background}) {
      const EyeCamera eye = testEye(pose, 64);
      RenderSettings s;
      s.eyeScale = factor;
      s.holeFillFrom = from;
      const EyeStats stats = renderer.renderEye(eye, s);
      const ColorImage gl = renderer.readColor();
      ASSERT_EQ(gl.width, eye.width);
      ASSERT_EQ(gl.height, eye.height);
      const RenderedEye cpu = renderReference(gpu.quantizedReference(), eye, s);
      ASSERT_EQ(cpu.color.width, factor * eye.width);
      const ColorImage reduced = reduceSupersampled(cpu, factor, s.holeFill, s.holeFillFrom).color;
      const double db = psnr(gl, reduced);
      std::printf("[ factor %d, holes %.2f%%, fill from %s ] GL against the reduced reference: %.2f dB\n", factor,
                  100 * cpu.holeFraction, holeFillFromName(from).data(), db);
      EXPECT_GT(db, kGlVersusReferenceDb) << "factor " << factor;
      EXPECT_NEAR(stats.holeFraction, cpu.holeFraction, conformance::kHoleFractionTolerance) << "factor " << factor;
      EXPECT_GE(cpu.holeFraction, minHoles) << "factor " << factor;
      EXPECT_NO_GL_ERROR();
    }
}

// Measured at the tests' sizes (512x256 panoramas, 128² eyes over 90°, 2x2-supersampled truth, 4 views), factor 3:
// thin 17.94 -> 18.75 dB at edges, corridor 30.00 -> 31.76; interiors +0.14 and +0.01; whole views +0.49 and +0.23.
// Bounds: +0.5 dB at edges, the interior no more than 0.2 dB lower, the whole view not lower.
TEST(Supersampling, SilhouettesGainAgainstGroundTruth) {
  for (const std::string name : {"thin", "corridor"}) {
    const Scene scene = makeBuiltinScene(name);
    const GpuSosDataset gpu(test::traceTestDataset(scene));
    SosRenderer renderer(gpu);
    RenderSettings plain, supersampled;
    supersampled.eyeScale = 3;
    std::map<std::string, double> edge, interior, whole;
    const auto poses = randomViewpoints(4, 7, SosParams{}, ViewpointRegion::Volume);
    for (const Pose& p : poses) {
      const EyeCamera eye = testEye(p);
      const EyeView truth = traceEyeView(scene, eye, test::traceOptions(2));
      for (const auto& [label, s] : {std::pair{"plain", plain}, std::pair{"x3", supersampled}}) {
        const ViewQuality q = evaluateView(renderer, truth, eye, s);
        edge[label] += q.edgePsnr / poses.size();
        interior[label] += q.interiorPsnr / poses.size();
        whole[label] += q.psnr / poses.size();
      }
    }
    std::printf("[ %s ] edge %.2f -> %.2f dB, interior %.2f -> %.2f, whole %.2f -> %.2f\n", name.c_str(), edge["plain"],
                edge["x3"], interior["plain"], interior["x3"], whole["plain"], whole["x3"]);
    EXPECT_GT(edge["x3"], edge["plain"] + 0.5) << name;
    EXPECT_GT(interior["x3"], interior["plain"] - 0.2) << name;
    EXPECT_GT(whole["x3"], whole["plain"]) << name;
  }
}

}  // namespace
}  // namespace sosvr::gles
