// An animation from Blender: tools/blender/make_test_animation.py (the Cycles test scene, its cube and sphere moving
// over two frames) rendered by render_sos.py --frame-start 1 --frame-end 2, imported by `sosvr import-blender` as an
// image sequence with each frame's Cycles views as that frame's ground truth, and scored frame by frame.
#include <gtest/gtest.h>

#include "blender_run.hpp"
#include "gl_test_context.hpp"
#include "scratch_folder.hpp"
#include "tool_process.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/scenes/ground_truth.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/view_evaluation.hpp"

namespace sosvr {
namespace {

// Measured here (512x256 panoramas, 128x96 views over 90°x80°, Cycles at 8 samples): each frame against its own
// truth 29.1–29.3 dB; a frame against the other frame's truth 8 dB lower (the cube moves 0.4 m across the views).
// Bounds: 26 dB against its own truth (BlenderViews holds 27 dB at twice the size), 3 dB apart.
constexpr double kMinOwnPsnr = 26.0;
constexpr double kMinSeparationDb = 3.0;

TEST(BlenderAnimation, EachFrameMatchesItsOwnCyclesViews) {
  if (!test::haveBlender()) SOSVR_SKIP_UNLESS_REQUIRED(test::kNoBlender);
  test::ScratchFolder scratch;
  const auto views = scratch.path() / "views.csv";
  std::ofstream(views) << "name,t,px,py,pz,qx,qy,qz,qw\n"
                          "ahead,0,0.05,0.02,-0.03,0,0,0,1\n"
                          "ahead_low,0,-0.06,-0.05,0.04,-0.1305262,0,0,0.9914449\n";
  ASSERT_EQ(test::renderWithBlender("make_test_animation.py", scratch.path() / "render",
                                    "--size 512x256 --samples 8 --frame-start 1 --frame-end 2 --views " + views.string() +
                                        " --view-size 128x96 --view-fov=-45,45,35,-45"),
            "");
  const auto sequence = scratch.path() / "sequence";
  const test::ToolRun import = test::runTool(SOSVR_TOOL, {"import-blender", (scratch.path() / "render").string(), "--out", sequence.string()},
                                             {}, scratch.path(), 300);
  ASSERT_EQ(import.exitCode, 0) << import.err;
  EXPECT_NE(import.out.find("2 frames (30 fps)"), std::string::npos) << import.out;

  test::glContext();
  std::vector<GroundTruthIndex> truth;
  std::vector<std::unique_ptr<gles::GpuSosDataset>> frames;
  for (std::int64_t k = 0; k < 2; ++k) {
    const SosDataset dataset = readSosDataset(sequence, nullptr, k);
    if (k == 0) {
      ASSERT_TRUE(dataset.manifest.sequence);
      EXPECT_EQ(dataset.manifest.sequence->frames, 2);
      EXPECT_EQ(dataset.manifest.sequence->rate.numerator, 30);
      EXPECT_EQ(dataset.manifest.sequence->rate.denominator, 1);
    }
    truth.push_back(readGroundTruthIndex(groundTruthFolder(sequence, k)));
    frames.push_back(std::make_unique<gles::GpuSosDataset>(dataset));
  }
  // psnr[f][t]: frame f rendered against frame t's truth, mean over the views.
  double psnr[2][2] = {};
  for (int f = 0; f < 2; ++f) {
    gles::SosRenderer renderer(*frames[static_cast<size_t>(f)]);
    for (int t = 0; t < 2; ++t) {
      const GroundTruthIndex& index = truth[static_cast<size_t>(t)];
      for (const TrajectorySample& view : index.views) {
        const EyeCamera eye{view.pose, index.camera.fov, index.camera.width, index.camera.height};
        const EyeView stored = readGroundTruthView(groundTruthFolder(sequence, t), view.name, index.camera);
        psnr[f][t] += gles::evaluateView(renderer, stored, eye, RenderSettings{}).psnr / static_cast<double>(index.views.size());
      }
    }
  }
  std::printf("frame 0: %.2f dB against its truth, %.2f against frame 1's; frame 1: %.2f, %.2f against frame 0's\n", psnr[0][0],
              psnr[0][1], psnr[1][1], psnr[1][0]);
  for (int f = 0; f < 2; ++f) {
    EXPECT_GT(psnr[f][f], kMinOwnPsnr) << "frame " << f;
    EXPECT_GT(psnr[f][f], psnr[f][1 - f] + kMinSeparationDb) << "frame " << f;
  }
  EXPECT_NO_GL_ERROR();
}

}  // namespace
}  // namespace sosvr
