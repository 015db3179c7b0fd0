// The distortion mesh's visibility mask on the renderer: what the headset shows is the same with and without it, and
// the pixels it hides are not shaded (black in the eye image).
#include <cstdio>

#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "gles/render_fixture.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/hidden_area_pass.hpp"
#include "sosvr/gles/readback.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_screen.hpp"
#include "sosvr/hmd/optics/visibility_mask.hpp"

namespace sosvr::gles {
namespace {

// Pixels whose sRGB8 codes differ in any channel.
int differingPixels(const ColorImage& a, const ColorImage& b) {
  int n = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3)
    for (size_t c = 0; c < 3; ++c)
      if (linearToSrgb8(a.rgb[i + c]) != linearToSrgb8(b.rgb[i + c])) {
        ++n;
        break;
      }
  return n;
}

TEST(VisibilityMask, TheHeadsetScreenIsTheSameWithAndWithoutIt) {
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("study")));
  // Cardboard's: its mesh leaves the eye buffer's corners unsampled (the Rifts' sample all of it).
  const hmd::ViewerProfile profile = hmd::readViewerProfile(SOSVR_SOURCE_DIR "/profiles/cardboard_v2.json");
  const hmd::DistortionMesh mesh = hmd::buildDistortionMesh(profile, hmd::Eye::Left, 32, 32);
  constexpr int kEyeWidth = 336, kEyeHeight = 400, kScreenWidth = 960, kScreenHeight = 540;
  Texture2D screen;
  screen.allocate(GL_SRGB8_ALPHA8, kScreenWidth, kScreenHeight);
  Framebuffer framebuffer;
  framebuffer.attach(GL_COLOR_ATTACHMENT0, screen).requireComplete("headset screen");
  const ScreenTarget target{&framebuffer, kScreenWidth, kScreenHeight};
  StereoScreen stereo;
  stereo.setLensMesh(0, mesh.vertexFloats(), mesh.indices);
  const EyeCamera eye{Pose{{0.06, -0.03, 0.04}, glm::angleAxis(0.8, glm::dvec3(0, 1, 0))}, mesh.eye_fov, kEyeWidth, kEyeHeight};
  for (const double eyeScale : {1.0, 0.5}) {
    RenderSettings s;
    s.eyeScale = eyeScale;
    SosRenderer renderer(gpu, s);
    const hmd::VisibilityMask mask = hmd::visibilityMask(mesh, kEyeWidth, kEyeHeight, hiddenAreaMarginPixels(s));
    const HiddenArea area(mask.hiddenTriangles);
    auto show = [&](const HiddenArea* hidden, ColorImage& eyeImage) {
      renderer.setHiddenArea(hidden);
      renderer.renderEye(eye, s);
      eyeImage = renderer.readColor();
      stereo.clear(target, glm::vec3(0.0f));
      stereo.drawEye(target, 0, renderer.outputTexture());
      return readSrgb8Color(framebuffer, kScreenWidth, kScreenHeight);
    };
    ColorImage plainEye, maskedEye;
    const ColorImage plain = show(nullptr, plainEye);
    const ColorImage masked = show(&area, maskedEye);
    EXPECT_NO_GL_ERROR();
    EXPECT_EQ(differingPixels(plain, masked), 0) << "eye scale " << eyeScale;
    // The mask does hide something (at this small eye the margin keeps most: 1.8% hidden at eye scale 1, 0.8% at
    // 0.5; 6.3% at 1344x1600): pixels of the eye image that were not black are.
    EXPECT_GT(mask.hiddenFraction, 0.005);
    EXPECT_GT(differingPixels(plainEye, maskedEye), mask.hiddenFraction / 2 * kEyeWidth * kEyeHeight) << "eye scale " << eyeScale;
  }
}

}  // namespace
}  // namespace sosvr::gles
