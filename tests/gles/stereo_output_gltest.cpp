// The one stereo output path every command renders through: each eye is what the renderer gives at the camera the
// output derives (mode, IPD, FOV, size), composed where it belongs; the lens's hidden area is the layout's, built
// once per buffer size and margin, and left to no later render; and every pass leaves GL's state at rest.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "gl_test_context.hpp"
#include "gles/render_fixture.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/gles/depth_submit_pass.hpp"
#include "sosvr/gles/pass_state.hpp"
#include "sosvr/gles/readback.hpp"
#include "sosvr/gles/stereo_output.hpp"

namespace sosvr::gles {
namespace {

// The largest sRGB8 code difference between `eye` and the width × height block of `screen` at column x0.
int largestDifferenceInBlock(const ColorImage& screen, int x0, const ColorImage& eye) {
  int largest = 0;
  for (int y = 0; y < eye.height; ++y)
    for (int x = 0; x < eye.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const float a = screen.rgb[(static_cast<size_t>(y) * screen.width + x0 + x) * 3 + c];
        const float b = eye.rgb[(static_cast<size_t>(y) * eye.width + x) * 3 + c];
        largest = std::max(largest, std::abs(linearToSrgb8(a) - linearToSrgb8(b)));
      }
  return largest;
}

const Pose kHead = test::poseLooking({0.05, -0.02, 0.03}, 0.7, 0.1);

TEST(StereoOutput, EachEyeIsTheRenderAtItsCameraInItsHalfOfTheScreen) {
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("study")));
  SosRenderer renderer(gpu);
  constexpr int kEye = 96;
  StereoLayout layout = windowLayout(2 * kEye, kEye, 90.0, true);
  layout.ipd = 0.07;
  StereoOutput output(layout);
  output.useOffscreenScreen(2 * kEye, kEye);
  const StereoFrame frame = output.render(renderer, kHead, RenderMode::Stereo6Dof, RenderSettings{});
  const ColorImage screen = output.readOffscreenScreen();
  ASSERT_EQ(frame.cameras.size(), 2u);
  const auto poses = eyePoses(kHead, RenderMode::Stereo6Dof, 0.07);
  for (int side = 0; side < 2; ++side) {
    const EyeCamera& camera = frame.cameras[static_cast<size_t>(side)];
    EXPECT_NEAR(glm::distance(camera.pose.position, poses[static_cast<size_t>(side)].position), 0.0, 1e-12) << side;
    EXPECT_EQ(camera.width, kEye);
    // Square pixels: the angles' tangents in the buffer's aspect.
    EXPECT_NEAR(std::tan(camera.fov.angleRight) / std::tan(camera.fov.angleUp), 1.0, 1e-12);
    renderer.renderEye(camera, RenderSettings{});
    // The pass-through quad samples texel centres: the half of the screen is the eye's image to the code.
    EXPECT_LE(largestDifferenceInBlock(screen, side * kEye, renderer.readColor()), 1) << "eye " << side;
  }
  EXPECT_NO_GL_ERROR();
}

TEST(StereoOutput, MonoIsOneViewAtTheModesHeadPoseFillingTheScreen) {
  const StereoOutput output(windowLayout(160, 90, 60.0, false));
  ASSERT_EQ(output.eyeCount(), 1u);
  EXPECT_EQ(output.eye(0).width, 160);
  const std::vector<Pose> eyes = output.eyePoses(kHead, RenderMode::Mono6Dof);
  ASSERT_EQ(eyes.size(), 1u);
  EXPECT_NEAR(glm::distance(eyes[0].position, eyePoses(kHead, RenderMode::Mono6Dof, 0.0)[0].position), 0.0, 1e-12);
  EXPECT_NEAR(std::tan(output.eye(0).fov.angleUp), std::tan(30.0 * M_PI / 180.0), 1e-12);
  EXPECT_NEAR(std::tan(output.eye(0).fov.angleRight) / std::tan(output.eye(0).fov.angleUp), 160.0 / 90.0, 1e-12);
}

TEST(StereoOutput, TheHiddenAreaIsTheLayoutsBuiltOncePerSizeAndMarginAndLeftToNoLaterRender) {
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("study")));
  SosRenderer renderer(gpu);
  constexpr int kEye = 64;
  StereoLayout layout = windowLayout(2 * kEye, kEye, 90.0, true);
  std::vector<std::tuple<int, int, int, double>> asked;
  // The left half of the view plane in front of the eye (x < 0), as two triangles.
  layout.hidden = [&](int side, int width, int height, double margin) {
    asked.emplace_back(side, width, height, margin);
    return std::vector<glm::vec2>{{-4, -4}, {0, -4}, {0, 4}, {-4, -4}, {0, 4}, {-4, 4}};
  };
  StereoOutput output(layout);
  const RenderSettings plain;
  output.render(renderer, kHead, RenderMode::Stereo6Dof, plain);
  output.render(renderer, kHead, RenderMode::Stereo6Dof, plain);
  ASSERT_EQ(asked.size(), 2u) << "once per eye, not per frame";
  EXPECT_EQ(asked[0], std::make_tuple(0, kEye, kEye, hiddenAreaMarginPixels(plain)));
  const std::vector<Pose> eyes = output.eyePoses(kHead, RenderMode::Stereo6Dof);
  output.renderEye(renderer, 0, eyes[0], plain);
  const ColorImage hidden = renderer.readColor();
  // Hidden pixels are black; the other half is the scene.
  auto luminance = [](const ColorImage& image, int x0, int x1) {
    double sum = 0.0;
    for (int y = 0; y < image.height; ++y)
      for (int x = x0; x < x1; ++x) sum += image.rgb[(static_cast<size_t>(y) * image.width + x) * 3 + 1];
    return sum;
  };
  EXPECT_EQ(luminance(hidden, 0, kEye / 2 - 1), 0.0);
  EXPECT_GT(luminance(hidden, kEye / 2 + 1, kEye), 0.0);
  renderer.renderEye(output.camera(0, eyes[0]), plain);
  EXPECT_GT(luminance(renderer.readColor(), 0, kEye / 2 - 1), 0.0) << "a render outside the output shades every pixel";
  // Another margin (eye scale 0.5 reaches further) and another size are asked for again.
  RenderSettings half;
  half.eyeScale = 0.5;
  output.renderEye(renderer, 0, eyes[0], half);
  output.setEye(0, output.eye(0).fov, 48, 48);
  output.renderEye(renderer, 0, eyes[0], plain);
  ASSERT_EQ(asked.size(), 4u);
  EXPECT_EQ(asked[2], std::make_tuple(0, kEye, kEye, hiddenAreaMarginPixels(half)));
  EXPECT_EQ(asked[3], std::make_tuple(0, 48, 48, hiddenAreaMarginPixels(plain)));
  output.invalidateHiddenAreas();  // the runtime changed its mask
  output.renderEye(renderer, 0, eyes[0], plain);
  EXPECT_EQ(asked.size(), 5u);
  EXPECT_NO_GL_ERROR();
}

TEST(StereoOutput, AnEyeGoesOntoTheScreenOrIntoADestinationNotBoth) {
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("room")));
  SosRenderer renderer(gpu);
  StereoOutput output(windowLayout(64, 32, 90.0, true));
  output.useOffscreenScreen(64, 32);
  const RenderTarget destination = makeRenderTarget(GL_SRGB8_ALPHA8, 32, 32, "destination");
  EXPECT_THROW(output.renderEye(renderer, 0, Pose{}, RenderSettings{}, &destination, RowOrder::BottomUp), Error);
  EXPECT_THROW(StereoOutput(StereoLayout{}), Error);
}

// Every pass that changes the stencil, depth, colour-mask or blend state puts it back: after eyes rendered with the
// hidden area, both splat layouts, the closing's mask, pixel classes, supersampling and work counting, and after
// the depth an OpenXR layer submits, GL rests.
TEST(PassState, EveryPassLeavesGlAtRest) {
  const GpuSosDataset gpu(test::traceTestDataset(makeBuiltinScene("study")));
  SosRenderer renderer(gpu);
  ASSERT_EQ(restingStateDifference(), "");
  StereoLayout layout = windowLayout(96, 48, 90.0, true);
  layout.hidden = [](int, int, int, double) { return std::vector<glm::vec2>{{-4, -4}, {-0.5f, -4}, {-0.5f, 4}}; };
  StereoOutput output(layout);
  std::vector<RenderSettings> variants(5);
  variants[1].splatTargets = SplatTargets::Packed;
  variants[2].maskClosing = false, variants[2].classifyPixels = false;
  variants[3].eyeScale = 2.0;
  variants[4].eyeScale = 0.5, variants[4].hypotheses = 2;
  for (const bool counting : {false, true}) {
    if (counting && !FragmentCounter::supported()) continue;
    renderer.setCountWork(counting);
    for (size_t v = 0; v < variants.size(); ++v) {
      output.render(renderer, kHead, RenderMode::Stereo6Dof, variants[v]);
      EXPECT_EQ(restingStateDifference(), "") << "variant " << v << (counting ? ", counting work" : "");
    }
  }
  renderer.setCountWork(false);
  const RenderTarget depth = [] {
    RenderTarget t;
    t.texture = Texture2D();
    t.texture.allocate(GL_DEPTH_COMPONENT32F, 48, 48);
    t.framebuffer = Framebuffer();
    t.framebuffer.attach(GL_DEPTH_ATTACHMENT, t.texture);
    t.width = t.height = 48;
    return t;
  }();
  DepthSubmitPass().draw(renderer.distanceTexture(), depth, output.eye(1).fov, 0.05f, RowOrder::BottomUp);
  EXPECT_EQ(restingStateDifference(), "") << "after the depth submit";
  // Put back on any exit, an exception's included.
  try {
    const ScopedPassState state(PassState::Stencil | PassState::Depth | PassState::ColorMask | PassState::Blend);
    glEnable(GL_STENCIL_TEST), glStencilMask(0x01), glEnable(GL_DEPTH_TEST), glDepthMask(GL_FALSE);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE), glEnable(GL_BLEND), glBlendFunc(GL_ONE, GL_ONE);
    EXPECT_NE(restingStateDifference(), "");
    throw std::runtime_error("a pass failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(restingStateDifference(), "");
  EXPECT_NO_GL_ERROR();
}

}  // namespace
}  // namespace sosvr::gles
