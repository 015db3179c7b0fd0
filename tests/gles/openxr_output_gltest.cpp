// What the OpenXR frame loop asks of the renderer, without a runtime: the eye rendered straight into an image the
// renderer does not own with its rows in GL's order (a swapchain image), and the merged distance as a depth layer.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "gles/render_fixture.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/gles/depth_submit_pass.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/readback.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {
namespace {

// A colour image (and optionally a depth image) of the eye's size, owned here as a runtime owns its swapchain's.
struct ForeignImage {
  Texture2D color, depth{NoCreate};
  RenderTarget target;

  ForeignImage(int width, int height, GLenum colorFormat, bool withDepth) {
    color.allocate(colorFormat, width, height);
    target.framebuffer = Framebuffer();
    target.framebuffer.attachForeign(GL_COLOR_ATTACHMENT0, color.id());
    if (withDepth) {
      depth = Texture2D();
      depth.allocate(GL_DEPTH_COMPONENT32F, width, height);
      target.framebuffer.attachForeign(GL_DEPTH_ATTACHMENT, depth.id());
    }
    target.framebuffer.requireComplete("test image");
    target.width = width;
    target.height = height;
  }
};

// In sRGB codes, as the images are stored.
int largestCodeDifference(const ColorImage& a, const ColorImage& b) {
  int d = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) d = std::max(d, std::abs(linearToSrgb8(a.rgb[i]) - linearToSrgb8(b.rgb[i])));
  return d;
}

class OpenXrOutput : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    test::glContext();
    dataset_ = new SosDataset(traceSos(makeBuiltinScene("room"), SosParams{}, 256, 128, test::traceOptions(1)));
    gpu_ = new GpuSosDataset(*dataset_);
  }
  static void TearDownTestSuite() {
    delete gpu_;
    delete dataset_;
  }
  static EyeCamera eye() {
    // Asymmetric and not square, so that a row mirror cannot pass for the identity.
    return EyeCamera{Pose{{0.03, -0.02, 0.01}, glm::angleAxis(0.3, glm::normalize(glm::dvec3(0.2, 1.0, 0.1)))}, Fov{-0.8, 0.7, 0.75, -0.6},
                     96, 80};
  }
  static SosDataset* dataset_;
  static GpuSosDataset* gpu_;
};
SosDataset* OpenXrOutput::dataset_ = nullptr;
GpuSosDataset* OpenXrOutput::gpu_ = nullptr;

// Rows in GL's order come from the composite (or the resolve) reading mirrored coordinates: the same pixels, so the
// image the runtime reads is the renderer's own turned upside down in memory, and readColor gives it back upright.
TEST_F(OpenXrOutput, ForeignBottomUpImageHoldsTheSameImageMirrored) {
  for (double eyeScale : {1.0, 0.5, 2.0}) {
    RenderSettings s;
    s.eyeScale = eyeScale;
    SosRenderer renderer(*gpu_, s);
    renderer.renderEye(eye(), s);
    const ColorImage own = renderer.readColor();
    ForeignImage image(eye().width, eye().height, GL_SRGB8_ALPHA8, false);
    renderer.renderEye(eye(), s, image.target, RowOrder::BottomUp);
    EXPECT_FALSE(renderer.outputTexture()) << "no output of its own is held while writing into another's";
    const ColorImage upright = renderer.readColor();
    // The image's memory, read as bottom-up rows: upright only if GL's row 0 holds the image's bottom row.
    const ColorImage raw = readSrgb8Color(&image.target.framebuffer, image.target.width, image.target.height, RowOrder::BottomUp);
    EXPECT_NO_GL_ERROR();
    if (eyeScale != 0.5) {
      // Texel fetches at mirrored integer positions (the supersampled resolve's too): exact.
      EXPECT_EQ(largestCodeDifference(own, upright), 0) << "eye scale " << eyeScale;
      EXPECT_EQ(largestCodeDifference(own, raw), 0) << "eye scale " << eyeScale;
    } else {
      // The resolve's bilinear read at 1 − v: the weights may differ in their last bit, so one sRGB code at most.
      EXPECT_LE(largestCodeDifference(own, upright), 1) << "eye scale " << eyeScale;
      EXPECT_LE(largestCodeDifference(own, raw), 1) << "eye scale " << eyeScale;
    }
    EXPECT_THROW(renderer.renderEye(EyeCamera{eye().pose, eye().fov, 32, 32}, s, image.target, RowOrder::BottomUp), Error);
  }
}

// The depth layer: window depth 1 − n/z of the pixel's eye-space depth z, 1 for no distance. Probed through the
// depth test: a full-screen triangle at window depth 0.5 drawn with GL_LESS covers exactly the pixels whose stored
// depth exceeds 0.5, i.e. z > 2n, which the CPU predicts from the renderer's distances.
TEST_F(OpenXrOutput, DepthLayerIsTheInfiniteFarProjectionOfTheMergedDistance) {
  RenderSettings s;
  SosRenderer renderer(*gpu_, s);
  const EyeCamera camera = eye();
  renderer.renderEye(camera, s);
  const DepthImage distance = renderer.readDistance();
  std::vector<double> z(distance.values.size());
  std::vector<double> finite;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const size_t i = static_cast<size_t>(y) * camera.width + x;
      const glm::dvec3 ray = camera.localRay(x + 0.5, y + 0.5);
      z[i] = distance.values[i] * -ray.z;
      if (std::isfinite(z[i])) finite.push_back(z[i]);
    }
  ASSERT_GT(finite.size(), z.size() / 2);
  std::sort(finite.begin(), finite.end());

  Texture2D white;
  const unsigned char texel[4] = {255, 255, 255, 255};
  white.allocate(GL_RGBA8, 1, 1).setImage(0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  const Program probe = buildProgram("fullscreen.vert", "resolve.frag");
  VertexArray vao;
  DepthSubmitPass depth;
  for (RowOrder order : {RowOrder::TopDown, RowOrder::BottomUp})
    for (double quantile : {0.25, 0.5, 0.75}) {
      const float nearZ = static_cast<float>(0.5 * finite[static_cast<size_t>(quantile * (finite.size() - 1))]);
      ForeignImage image(camera.width, camera.height, GL_RGBA8, true);
      vao.bind();
      depth.draw(renderer.distanceTexture(), image.target, camera.fov, nearZ, order);
      image.target.framebuffer.bind();
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      probe.use();
      white.bind(0);
      glUniform1i(glGetUniformLocation(probe.id(), "uImage"), 0);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glDepthMask(GL_FALSE);
      glViewport(0, 0, camera.width, camera.height);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glDepthMask(GL_TRUE);
      glDisable(GL_DEPTH_TEST);
      std::vector<unsigned char> rgba(static_cast<size_t>(camera.width) * camera.height * 4);
      glReadPixels(0, 0, camera.width, camera.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
      EXPECT_NO_GL_ERROR();
      int wrong = 0, covered = 0;
      for (int row = 0; row < camera.height; ++row)
        for (int x = 0; x < camera.width; ++x) {
          const int y = order == RowOrder::BottomUp ? camera.height - 1 - row : row;  // the image row of GL row `row`
          const double zi = z[static_cast<size_t>(y) * camera.width + x];
          const bool drawn = rgba[(static_cast<size_t>(row) * camera.width + x) * 4] == 255;
          covered += drawn;
          // At the threshold itself float rounding decides; 1e-4 of it either side is not judged.
          if (std::isfinite(zi) && std::abs(zi - 2.0 * nearZ) < 2e-4 * nearZ) continue;
          wrong += drawn != (!std::isfinite(zi) || zi > 2.0 * nearZ);
        }
      EXPECT_EQ(wrong, 0) << "near " << nearZ << (order == RowOrder::BottomUp ? " bottom-up" : " top-down");
      EXPECT_GT(covered, 0);
      EXPECT_LT(covered, camera.width * camera.height);
    }
}

// OpenXR's hidden triangle mesh: the pixels under it are neither closed nor merged (black, no distance) and every
// covered pixel elsewhere is exactly what it is without the mesh.
TEST_F(OpenXrOutput, HiddenAreaIsNotShadedAndChangesNoOtherCoveredPixel) {
  RenderSettings s;
  SosRenderer renderer(*gpu_, s);
  const EyeCamera camera = eye();
  renderer.renderEye(camera, s);
  const ColorImage plain = renderer.readColor();
  const DepthImage plainDistance = renderer.readDistance();
  const std::vector<std::uint8_t> plainHoles = renderer.readHoles();
  // Two corners, as a lens hides them: the triangles' corners on the z = -1 plane, (tan right, tan up).
  const float l = std::tan(-0.8f), r = std::tan(0.7f), u = std::tan(0.75f), d = std::tan(-0.6f);
  const std::vector<glm::vec2> hidden = {{l, u}, {l + 0.6f, u}, {l, u - 0.5f}, {r, d}, {r, d + 0.7f}, {r - 0.4f, d}};
  const HiddenArea area(hidden);
  renderer.setHiddenArea(&area);
  renderer.renderEye(camera, s);
  const ColorImage masked = renderer.readColor();
  const DepthImage maskedDistance = renderer.readDistance();
  EXPECT_NO_GL_ERROR();
  // Which pixel centres the triangles cover (away from their edges, where the rasterizer's rule decides).
  auto inside = [&](double x, double y, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    const glm::dvec3 ray = camera.localRay(x, y);
    const glm::dvec2 p(ray.x / -ray.z, ray.y / -ray.z);
    auto side = [&](const glm::vec2& u0, const glm::vec2& u1) { return (u1.x - u0.x) * (p.y - u0.y) - (u1.y - u0.y) * (p.x - u0.x); };
    const double s0 = side(a, b), s1 = side(b, c), s2 = side(c, a);
    return (s0 > 1e-3 && s1 > 1e-3 && s2 > 1e-3) || (s0 < -1e-3 && s1 < -1e-3 && s2 < -1e-3) ? 1
           : (std::abs(s0) <= 1e-3 || std::abs(s1) <= 1e-3 || std::abs(s2) <= 1e-3)          ? -1
                                                                                             : 0;
  };
  int hiddenPixels = 0, comparedPixels = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const int a = inside(x + 0.5, y + 0.5, hidden[0], hidden[1], hidden[2]),
                b = inside(x + 0.5, y + 0.5, hidden[3], hidden[4], hidden[5]);
      if (a < 0 || b < 0) continue;  // on an edge
      const size_t i = static_cast<size_t>(y) * camera.width + x;
      if (a == 1 || b == 1) {
        ++hiddenPixels;
        EXPECT_TRUE(std::isinf(maskedDistance.values[i])) << x << "," << y;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(masked.rgb[i * 3 + c], 0.0f) << x << "," << y;
        continue;
      }
      if (plainHoles[i]) continue;  // a hole's fill may reach into the hidden area's neighbourhood
      ++comparedPixels;
      EXPECT_EQ(maskedDistance.values[i], plainDistance.values[i]) << x << "," << y;
      for (int c = 0; c < 3; ++c) EXPECT_EQ(masked.rgb[i * 3 + c], plain.rgb[i * 3 + c]) << x << "," << y;
    }
  EXPECT_GT(hiddenPixels, 400);
  EXPECT_GT(comparedPixels, 4000);
  // Off again: the frame is the plain one.
  renderer.setHiddenArea(nullptr);
  renderer.renderEye(camera, s);
  EXPECT_EQ(largestCodeDifference(renderer.readColor(), plain), 0);
  EXPECT_THROW(HiddenArea(std::vector<glm::vec2>{{0, 0}, {1, 1}}), Error);
}

}  // namespace
}  // namespace sosvr::gles
