// The distortion pass on llvmpipe: dots drawn into an eye buffer land, per colour channel, where the lens model says.
#include <algorithm>
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "sosvr/gles/distortion_pass.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/readback.hpp"
#include "sosvr/gles/stereo_screen.hpp"
#include "sosvr/hmd/optics/distortion_mesh.hpp"

namespace sosvr::gles {
namespace {

using hmd::Eye;

TEST(DistortionPass, GridDotsLandWhereTheModelSaysInEachChannel) {
  const hmd::ViewerProfile profile = hmd::readViewerProfile(SOSVR_SOURCE_DIR "/profiles/rift_dk2.json");
  constexpr int kEye = 512, kDot = 2;  // eye buffer size; dots of (2·kDot+1)² white pixels
  constexpr int kViewW = 480, kViewH = 540;  // one eye's viewport on the output (the DK2's 960 × 1080, halved)
  std::vector<glm::dvec2> dots;
  std::vector<uint8_t> eyePixels(static_cast<size_t>(kEye) * kEye * 4, 0);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const int cx = 80 + i * 88, cy = 80 + j * 88;  // pixel centres at (cx + 0.5, cy + 0.5)
      dots.push_back({(cx + 0.5) / kEye, (cy + 0.5) / kEye});
      for (int y = cy - kDot; y <= cy + kDot; ++y)
        for (int x = cx - kDot; x <= cx + kDot; ++x)
          for (int c = 0; c < 4; ++c) eyePixels[(static_cast<size_t>(y) * kEye + x) * 4 + c] = 255;
    }
  Texture2D eye;
  eye.allocate(GL_RGBA8, kEye, kEye).setImage(0, GL_RGBA, GL_UNSIGNED_BYTE, eyePixels.data()).setFilter(GL_LINEAR, GL_LINEAR);

  Texture2D screen;
  screen.allocate(GL_RGBA8, 2 * kViewW, kViewH);
  Framebuffer framebuffer;
  framebuffer.attach(GL_COLOR_ATTACHMENT0, screen);
  framebuffer.bind();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);

  DistortionPass pass;
  for (Eye side : {Eye::Left, Eye::Right}) {
    const hmd::DistortionMesh mesh = hmd::buildDistortionMesh(profile, side);
    const auto gpuMesh = pass.upload(mesh.vertexFloats(), mesh.indices);
    pass.draw(gpuMesh, eye, side == Eye::Left ? 0 : kViewW, 0, kViewW, kViewH);
  }
  EXPECT_NO_GL_ERROR();
  std::vector<uint8_t> out(static_cast<size_t>(2 * kViewW) * kViewH * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, 2 * kViewW, kViewH, GL_RGBA, GL_UNSIGNED_BYTE, out.data());

  double worst = 0.0;
  int measured = 0;
  for (Eye side : {Eye::Left, Eye::Right}) {
    const Fov sideFov = hmd::eyeFov(profile, side);
    for (const glm::dvec2& uv : dots)
      for (int c = 0; c < 3; ++c) {
        // Where the model puts the dot, in output pixels (row 0 = the screen's top).
        const glm::dvec2 ndc = hmd::screenFromTangent(profile, side, hmd::tangentFromEyeUv(sideFov, uv), c);
        const glm::dvec2 expected((ndc.x + 1) / 2 * kViewW + (side == Eye::Left ? 0 : kViewW), (1 - ndc.y) / 2 * kViewH);
        if (expected.x < 8 || expected.y < 8 || expected.x > 2 * kViewW - 8 || expected.y > kViewH - 8) continue;
        // The dot's centroid in that channel, within a window around the expectation.
        double sum = 0, sx = 0, sy = 0;
        for (int y = static_cast<int>(expected.y) - 7; y <= static_cast<int>(expected.y) + 7; ++y)
          for (int x = static_cast<int>(expected.x) - 7; x <= static_cast<int>(expected.x) + 7; ++x) {
            const double v = out[(static_cast<size_t>(y) * 2 * kViewW + x) * 4 + static_cast<size_t>(c)];
            sum += v, sx += v * (x + 0.5), sy += v * (y + 0.5);
          }
        ASSERT_GT(sum, 0.0) << "no dot near " << expected.x << "," << expected.y;
        worst = std::max(worst, glm::length(glm::dvec2(sx / sum, sy / sum) - expected));
        ++measured;
      }
  }
  EXPECT_GE(measured, 100);
  // Measured 0.11 px on llvmpipe. Tolerance 0.25 px: the mesh's interpolation (≤ 0.32 px of a 1344 px buffer,
  // about 0.1 px at this size), 8-bit sampling, and the centroid of a dot that the lens magnifies unevenly across
  // its 5 px. A flipped axis, a swapped eye or a wrong channel is off by many pixels.
  EXPECT_LT(worst, 0.25) << "worst centroid error in output pixels";
}

TEST(DistortionPass, ChannelsSeparateTowardTheEdgeByTheAberrationRatio) {
  // A white eye buffer through the DK2 mesh: the red image is smaller than the green, the blue larger, so toward
  // the outer edge blue survives where red is already black.
  const hmd::ViewerProfile profile = hmd::readViewerProfile(SOSVR_SOURCE_DIR "/profiles/rift_dk2.json");
  std::vector<uint8_t> white(64 * 64 * 4, 255);
  Texture2D eye;
  eye.allocate(GL_RGBA8, 64, 64).setImage(0, GL_RGBA, GL_UNSIGNED_BYTE, white.data()).setFilter(GL_NEAREST, GL_NEAREST);
  Texture2D screen;
  screen.allocate(GL_RGBA8, 240, 270);
  Framebuffer framebuffer;
  framebuffer.attach(GL_COLOR_ATTACHMENT0, screen);
  framebuffer.bind();
  DistortionPass pass;
  const hmd::DistortionMesh mesh = hmd::buildDistortionMesh(profile, Eye::Left);
  const auto gpuMesh = pass.upload(mesh.vertexFloats(), mesh.indices);
  pass.draw(gpuMesh, eye, 0, 0, 240, 270);
  std::vector<uint8_t> out(240 * 270 * 4);
  glReadPixels(0, 0, 240, 270, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  size_t red = 0, green = 0, blue = 0;
  for (size_t i = 0; i < out.size(); i += 4) red += out[i] > 127, green += out[i + 1] > 127, blue += out[i + 2] > 127;
  EXPECT_GT(red, green);  // red samples closer in (0.985): it stays inside the eye buffer over more of the screen
  EXPECT_GT(green, blue);
  EXPECT_NO_GL_ERROR();
}

// An sRGB eye image (as the renderer writes) shown on a headset screen keeps its codes: stored through an sRGB8
// target, or encoded by the shader on a target that keeps values as written (a window). Without either it darkens.
TEST(DistortionPass, KeepsSrgbCodesOnAnSrgbTargetAndOnAWindowLikeTarget) {
  std::vector<uint8_t> grey(8 * 8 * 4, 128);
  Texture2D eye;
  eye.allocate(GL_SRGB8_ALPHA8, 8, 8).setImage(0, GL_RGBA, GL_UNSIGNED_BYTE, grey.data()).setFilter(GL_LINEAR, GL_LINEAR);
  DistortionPass pass;
  const auto quad = pass.uploadPassThrough();
  auto centreCode = [&](GLenum format, bool encode) {
    Texture2D screen;
    screen.allocate(format, 16, 16);
    Framebuffer framebuffer;
    framebuffer.attach(GL_COLOR_ATTACHMENT0, screen);
    framebuffer.bind();
    pass.draw(quad, eye, 0, 0, 16, 16, true, encode);
    std::array<uint8_t, 4> pixel{};
    glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
    return static_cast<int>(pixel[0]);
  };
  EXPECT_NEAR(centreCode(GL_SRGB8_ALPHA8, false), 128, 1);
  EXPECT_NEAR(centreCode(GL_RGBA8, true), 128, 1);
  EXPECT_NEAR(centreCode(GL_RGBA8, false), 55, 1);  // linear 0.216 stored as a code: the darkening avoided above
  EXPECT_NO_GL_ERROR();
}

// The stereo screen puts each eye in its own half, over the clear colour, whatever was bound before: left red, right
// green, pass-through (no lenses) on an sRGB8 screen; with a lens mesh on one eye, that half is black where the lens
// shows nothing of the eye buffer (its corners) and the other half stays full.
TEST(StereoScreen, EachEyeFillsItsHalfThroughItsMeshAfterTheClear) {
  auto solid = [](uint8_t r, uint8_t g) {
    const std::vector<uint8_t> pixels(4 * 4 * 4, 0);
    std::vector<uint8_t> out = pixels;
    for (size_t i = 0; i < out.size(); i += 4) out[i] = r, out[i + 1] = g, out[i + 3] = 255;
    Texture2D eye;
    eye.allocate(GL_SRGB8_ALPHA8, 4, 4).setImage(0, GL_RGBA, GL_UNSIGNED_BYTE, out.data()).setFilter(GL_LINEAR, GL_LINEAR);
    return eye;
  };
  const Texture2D left = solid(255, 0), right = solid(0, 255);
  constexpr int kW = 64, kH = 32;
  Texture2D screen;
  screen.allocate(GL_SRGB8_ALPHA8, kW, kH);
  Framebuffer framebuffer;
  framebuffer.attach(GL_COLOR_ATTACHMENT0, screen).requireComplete("stereo screen test");
  const ScreenTarget target{&framebuffer, kW, kH};
  StereoScreen stereo;
  auto draw = [&] {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);  // whatever the renderer left bound
    stereo.clear(target, glm::vec3(0.0f, 0.0f, 1.0f));
    stereo.drawEye(target, 0, left);
    stereo.drawEye(target, 1, right);
    return readSrgb8Color(framebuffer, kW, kH);
  };
  const ColorImage passThrough = draw();
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float* p = &passThrough.rgb[(static_cast<size_t>(y) * kW + x) * 3];
      ASSERT_NEAR(p[0], x < kW / 2 ? 1.0f : 0.0f, 1e-3f) << x << "," << y;
      ASSERT_NEAR(p[1], x < kW / 2 ? 0.0f : 1.0f, 1e-3f) << x << "," << y;
      ASSERT_NEAR(p[2], 0.0f, 1e-3f) << x << "," << y;
    }
  const hmd::ViewerProfile profile = hmd::readViewerProfile(SOSVR_SOURCE_DIR "/profiles/rift_dk2.json");
  const hmd::DistortionMesh mesh = hmd::buildDistortionMesh(profile, Eye::Left, 16, 16);
  stereo.setLensMesh(0, mesh.vertexFloats(), mesh.indices);
  const ColorImage lensed = draw();
  auto at = [&](int x, int y) { return &lensed.rgb[(static_cast<size_t>(y) * kW + x) * 3]; };
  EXPECT_LT(std::max(at(0, 0)[0], at(0, 0)[2]), 1e-3f);  // the left lens's corner: beyond the eye buffer, black
  EXPECT_NEAR(at(kW / 4, kH / 2)[0], 1.0f, 1e-2f);  // its centre: the left eye
  EXPECT_NEAR(at(kW - 1, 0)[1], 1.0f, 1e-3f);      // the right eye still fills its half
  EXPECT_NO_GL_ERROR();
}

}  // namespace
}  // namespace sosvr::gles
