// sos_geometry.glsl (float32, on the GL driver) against core's double-precision maps, evaluated on the same
// float-rounded inputs so that the difference measured is the shader's arithmetic alone.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/test_random.hpp"
#include "gl_test_context.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/sos_uniforms.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {
namespace {

constexpr int kSide = 256;  // 65,536 evaluations per draw
const PanoramaGrid kGrid{4096, 2048};

// Runs geometry_check.frag once over a kSide² grid of inputs; returns one vec4 per input.
std::vector<glm::vec4> evaluateOnGpu(const SosParams& params, PanoramaId id, int direction,
                                     const std::vector<glm::vec4>& inputs) {
  Texture2D input;
  input.allocate(GL_RGBA32F, kSide, kSide).setFilter(GL_NEAREST, GL_NEAREST).setImage(0, GL_RGBA, GL_FLOAT, inputs.data());
  Texture2D output;
  output.allocate(GL_RGBA32F, kSide, kSide);
  Framebuffer fbo;
  fbo.attach(GL_COLOR_ATTACHMENT0, output).requireComplete("geometry check target");
  const Program program = buildProgram("fullscreen.vert", "geometry_check.frag", {sosProfileDefine(params.profile)});
  program.use();
  input.bind(0);
  program.set("uInput", 0);
  SosGeometryUniforms(program, "uSos").set(params);
  program.set("uPanorama", panoramaVector(id));
  program.set("uDirection", direction);
  VertexArray vao;
  vao.bind();
  fbo.bind();
  glViewport(0, 0, kSide, kSide);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  std::vector<glm::vec4> result(inputs.size());
  glReadPixels(0, 0, kSide, kSide, GL_RGBA, GL_FLOAT, result.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_NO_GL_ERROR();
  return result;
}

glm::vec4 toFloat(const HomogeneousPoint& p) {
  // Unit-length xyz keeps float32 in range for kilometre depths; the point is unchanged (homogeneous scale).
  const double n = glm::length(p.xyz);
  return glm::vec4(glm::dvec3(p.xyz / n), p.w / n);
}

struct Errors {
  std::vector<double> pixel;
  std::vector<double> depth;
  double percentile(std::vector<double> v, double q) const {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[static_cast<size_t>(q * (v.size() - 1))];
  }
};

class GlslGeometry : public testing::TestWithParam<RadiusProfile> {};

// Bound, in pixels of a 4096×2048 panorama (one pixel = 1.53e-3 rad): float32 has a relative precision of 6e-8, and
// the inverse chains length, sqrt and two atans (llvmpipe's atan is good to about 1e-6 rad; asin, at 1e-4 rad, is kept
// out of the shader for that reason). Measured on llvmpipe the worst of 65,536 points per panorama is 2e-3 px (cosine,
// pole_merge) to 7e-3 px (constant, whose near-tangent rays are the worst conditioned); p99 is 1.3e-3 px. 0.02 px leaves
// about 3× margin over the worst and is 25× below the 0.5 px at which a lookup would read the wrong texel.
// Inverse depth: measured 2.3e-7 relative (4 ulps); bound 2e-6.
constexpr double kPixelBound = 0.02;
constexpr double kInverseDepthBound = 2e-6;

TEST_P(GlslGeometry, InverseMapMatchesDoubleWithinBound) {
  SosParams params;
  params.profile = GetParam();
  test::Random rng(21);
  for (PanoramaId id : kPanoramas) {
    std::vector<glm::vec4> inputs(kSide * kSide);
    for (auto& in : inputs) {
      const double azimuth = kGrid.azimuth(rng.uniform(0.0, kGrid.width));
      const double elevation = kGrid.elevation(rng.uniform(0.5, kGrid.height - 0.5));  // pixel centres, poles included
      const double inverseDepth = rng.chance(0.1) ? 0.0 : 1.0 / rng.logUniform(0.3, 1e4);
      in = toFloat(forwardMap(params, id, azimuth, elevation, inverseDepth));
    }
    const std::vector<glm::vec4> gpu = evaluateOnGpu(params, id, 0, inputs);
    Errors errors;
    int unseenMismatch = 0;
    for (size_t i = 0; i < inputs.size(); ++i) {
      const auto ref = inverseMap(params, id, HomogeneousPoint{glm::dvec3(inputs[i]), static_cast<double>(inputs[i].w)});
      if (!ref || gpu[i].w != 1.0f) {
        unseenMismatch += (ref.has_value() != (gpu[i].w == 1.0f));
        continue;
      }
      double dx = std::abs(kGrid.columnOf(gpu[i].x) - kGrid.columnOf(ref->azimuth));
      dx = std::min(dx, kGrid.width - dx) * std::cos(ref->elevation);
      const double dy = std::abs(kGrid.rowOf(gpu[i].y) - kGrid.rowOf(ref->elevation));
      errors.pixel.push_back(std::max(dx, dy));
      errors.depth.push_back(ref->inverseDepth == 0.0 ? std::abs(gpu[i].z)
                                                      : std::abs(gpu[i].z - ref->inverseDepth) / ref->inverseDepth);
    }
    EXPECT_EQ(unseenMismatch, 0);
    const double maxPixel = errors.percentile(errors.pixel, 1.0), maxDepth = errors.percentile(errors.depth, 1.0);
    std::printf("[ %s %s ] max %.2e px, p99 %.2e px, max inverse-depth error %.2e\n",
                std::string(radiusProfileName(params.profile)).c_str(), std::string(panoramaName(id)).c_str(), maxPixel,
                errors.percentile(errors.pixel, 0.99), maxDepth);
    EXPECT_LT(maxPixel, kPixelBound);
    EXPECT_LT(maxDepth, kInverseDepthBound);
  }
}

TEST_P(GlslGeometry, ForwardMapMatchesDoubleWithinBound) {
  SosParams params;
  params.profile = GetParam();
  test::Random rng(22);
  const PanoramaId id{1, -1};
  std::vector<glm::vec4> inputs(kSide * kSide);
  for (auto& in : inputs) {
    in = glm::vec4(kGrid.azimuth(rng.uniform(0.0, kGrid.width)), kGrid.elevation(rng.uniform(0.5, kGrid.height - 0.5)),
                   rng.chance(0.1) ? 0.0 : 1.0 / rng.logUniform(0.3, 1e4), 0.0);
  }
  const std::vector<glm::vec4> gpu = evaluateOnGpu(params, id, 1, inputs);
  double worst = 0.0;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const HomogeneousPoint ref = forwardMap(params, id, inputs[i].x, inputs[i].y, inputs[i].z);
    // Compare as an angle seen from the rig centre and a relative depth: both scale-free, finite or not.
    const glm::dvec3 a = glm::normalize(ref.xyz), b = glm::normalize(glm::dvec3(gpu[i]));
    const double angle = 2.0 * std::asin(std::min(1.0, glm::length(a - b) / 2.0));
    worst = std::max(worst, angle / (2.0 * std::numbers::pi / kGrid.width));
    EXPECT_NEAR(gpu[i].w, ref.w, 1e-7 * ref.w);
  }
  std::printf("[ forward %s ] max %.2e px\n", std::string(radiusProfileName(params.profile)).c_str(), worst);
  EXPECT_LT(worst, kPixelBound);
}

INSTANTIATE_TEST_SUITE_P(Profiles, GlslGeometry,
                         testing::Values(RadiusProfile::Cosine, RadiusProfile::Constant, RadiusProfile::PoleMerge),
                         [](const auto& info) { return std::string(radiusProfileName(info.param)); });

}  // namespace
}  // namespace sosvr::gles
