// The footprint lookup (RenderSettings::footprint): the colour mip chain read at the eye pixel's footprint. It
// changes nothing where a pixel covers under two texels (at the seam and at the poles too), and where the panorama is
// much finer than the eye it comes closer to supersampled ground truth than reading level 0 alone.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "gles/render_fixture.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/render/reference_renderer.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "test_numbers.hpp"

namespace sosvr::gles {
namespace {

using test::poseLooking;

using test::kPi;

RenderSettings withFootprint() {
  RenderSettings s;
  s.footprint = Footprint::Trilinear;
  return s;
}

double largestDifference(const ColorImage& a, const ColorImage& b) {
  double worst = 0.0;
  for (size_t i = 0; i < a.rgb.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(a.rgb[i] - b.rgb[i])));
  return worst;
}

// At the fixture's matched sampling (128 px per 90° against 512 per 360°) an eye pixel covers about 1.3 texels, so
// every lookup reads level 0 alone and the result is off's, to float rounding.
// Looking straight back puts the azimuth seam (θ = ±π) down the middle of the view: a neighbour's x a whole width
// away would read as a footprint of 512 texels and blur that column. Looking at the zenith and the nadir, where an x
// texel shrinks to nothing, a footprint counted in raw texels would blur the pole; counted in angle it does not.
TEST(FootprintLookup, ChangesNothingWhereAPixelCoversUnderTwoTexels) {
  const SosDataset dataset = test::traceTestDataset(makeBuiltinScene("room"));
  const GpuSosDataset gpu(dataset, ColorLevels::MipChain);
  SosRenderer renderer(gpu, withFootprint());
  const glm::dvec3 at(0.04, 0.02, -0.03);
  for (const Pose& pose : {poseLooking(at, kPi, 0.0), poseLooking(at, kPi, 1.4), poseLooking(at, 0.3, -1.4)}) {
    const EyeCamera eye = test::testEye(pose);
    renderer.renderEye(eye, RenderSettings{});
    const ColorImage plain = renderer.readColor();
    renderer.renderEye(eye, withFootprint());
    const ColorImage footprint = renderer.readColor();
    EXPECT_LT(largestDifference(plain, footprint), 1e-5) << "pitch " << glm::pitch(pose.orientation);
  }
  EXPECT_NO_GL_ERROR();
}

// A panorama 8× finer than the eye (1024 px per 360° against 32 px per 90°: 3 to 10 texels per eye pixel, corner to
// centre): level 0 alone aliases, the footprint lookup averages what the pixel covers. Against 8 x 8 supersampled truth, over views that
// look at the horizon, up and down, it must gain at least 2 dB in every scene tried (measured on llvmpipe: study
// 17.52 -> 22.35, room 28.33 -> 37.74, outdoor 23.37 -> 29.25 dB).
TEST(FootprintLookup, ComesCloserToSupersampledTruthWhereThePanoramaIsFinerThanTheEye) {
  for (const char* name : {"study", "room", "outdoor"}) {
    const Scene scene = makeBuiltinScene(name);
    const SosDataset dataset = traceSos(scene, SosParams{}, 1024, 512, test::traceOptions(1));
    const GpuSosDataset gpu(dataset, ColorLevels::MipChain);
    SosRenderer renderer(gpu, withFootprint());
    double plainDb = 0.0, footprintDb = 0.0;
    const glm::dvec3 at(0.05, 0.01, -0.04);
    const std::vector<Pose> poses = {poseLooking(at, 0.4, 0.0), poseLooking(at, 2.2, 0.7), poseLooking(at, -2.0, -0.6)};
    for (const Pose& pose : poses) {
      const EyeCamera eye = test::testEye(pose, 32);
      const ColorImage truth = traceEyeView(scene, eye, test::traceOptions(8)).color;
      renderer.renderEye(eye, RenderSettings{});
      plainDb += psnr(renderer.readColor(), truth) / static_cast<double>(poses.size());
      renderer.renderEye(eye, withFootprint());
      footprintDb += psnr(renderer.readColor(), truth) / static_cast<double>(poses.size());
    }
    std::printf("[ %s ] level 0 %.2f dB, footprint %.2f dB\n", name, plainDb, footprintDb);
    EXPECT_GT(footprintDb, plainDb + 2.0) << name;
  }
  EXPECT_NO_GL_ERROR();
}

// The chain costs a third more colour memory, so it is uploaded only when asked for; a footprint lookup on a dataset
// without it says so at once rather than reading levels that do not exist. The CPU reference has no screen-space
// derivatives and refuses it too.
TEST(FootprintLookup, NeedsTheMipChainAndSaysSo) {
  const SosDataset dataset = traceSos(makeBuiltinScene("room"), SosParams{}, 64, 32, test::traceOptions(1));
  const GpuSosDataset base(dataset);
  const GpuSosDataset chained(dataset, ColorLevels::MipChain);
  EXPECT_EQ(base.panorama(0).color.levels(), 1);
  EXPECT_EQ(chained.panorama(0).color.levels(), 7);  // 64x32 … 1x1
  EXPECT_GT(chained.memoryBytes(), base.memoryBytes());
  try {
    SosRenderer renderer(base, withFootprint());
    FAIL() << "a footprint lookup without the chain was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("without it"), std::string::npos) << e.what();
  }
  SosRenderer renderer(base);
  EXPECT_THROW(renderer.renderEye(test::testEye(Pose{}, 16), withFootprint()), Error);
  EXPECT_THROW(renderReference(dataset, test::testEye(Pose{}, 16), withFootprint()), Error);
  EXPECT_NO_GL_ERROR();
}

}  // namespace
}  // namespace sosvr::gles
