// sosvr against Blender's own views: a scene of textured objects around the camera and a sky at infinity
// (tools/blender/make_test_scene.py), rendered by Cycles into an SOS and into perspective views at eye poses inside
// the viewing volume; the SOS is imported and rendered by the GLES renderer at the same poses. No code of ours made
// the truth, so this checks the whole chain: Blender's conventions as the import reads them, the depth conversion,
// and the renderer's geometry and resampling.
#include <gtest/gtest.h>

#include "blender_run.hpp"
#include "gl_test_context.hpp"
#include "sosvr/core/data/blender_import.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/view_evaluation.hpp"

namespace sosvr {
namespace {

class BlenderViews : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::haveBlender()) return;
    folder_ = std::filesystem::temp_directory_path() / ("sosvr_blender_views_" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
    const auto views = folder_ / "views.csv";
    // Eye poses inside the viewing volume (ρ 0.2 m, λ 0.1 m), one at its edge, looking all around.
    std::ofstream(views) << "name,t,px,py,pz,qx,qy,qz,qw\n"
                            "ahead,0,0.05,0.02,-0.03,0,0,0,1\n"
                            "right,0,-0.08,-0.04,0.05,0,-0.7071068,0,0.7071068\n"
                            "behind,0,0.1,0.05,0.08,0,1,0,0\n"
                            "left_down,0,-0.03,0.0,-0.1,-0.0922960,0.7010574,0.0922960,0.7010574\n"
                            "edge,0,0.17,-0.09,-0.1,0,0.3826834,0,0.9238795\n";
    failedLog_ = test::renderWithBlender("make_test_scene.py", folder_ / "render",
                                         "--size 1024x512 --samples 16 --views " + views.string() +
                                             " --view-size 160x128 --view-fov=-40,50,35,-45");
  }
  static void TearDownTestSuite() {
    if (!folder_.empty()) std::filesystem::remove_all(folder_);
  }
  void SetUp() override {
    if (!test::haveBlender()) SOSVR_SKIP_UNLESS_REQUIRED(test::kNoBlender);
    ASSERT_EQ(failedLog_, "");
  }

  // Every view rendered by sosvr with `settings` and compared with Cycles'.
  static std::vector<ViewQuality> evaluate(const RenderSettings& settings) {
    test::glContext();
    const auto render = folder_ / "render";
    const BlenderRender manifest = readBlenderRender(render);
    const gles::GpuSosDataset gpu(importBlenderSos(render, manifest));
    gles::SosRenderer renderer(gpu);
    std::vector<ViewQuality> out;
    for (size_t k = 0; k < manifest.views.views.size(); ++k) {
      const GroundTruthCamera& c = manifest.views.camera;
      const EyeCamera eye{manifest.views.views[k].pose, c.fov, c.width, c.height};
      out.push_back(gles::evaluateView(renderer, importBlenderView(render, manifest, k), eye, settings));
      std::printf("%s: PSNR %.2f dB, SSIM %.4f, distance error median %.4f%% p90 %.4f%%, far-field mismatch %.3f%%\n",
                  manifest.views.views[k].name.c_str(), out.back().psnr, out.back().ssim, 100 * out.back().distanceErrorMedian,
                  100 * out.back().distanceErrorP90, 100 * out.back().farFieldMismatch);
    }
    return out;
  }
  static std::filesystem::path folder_;
  static std::string failedLog_;
};
std::filesystem::path BlenderViews::folder_;
std::string BlenderViews::failedLog_;

// Bounds, from runs here (1024×512 panoramas, 160×128 views over 90°×80°, Cycles at 16 samples with its 1.5 px
// filter): PSNR 30.0–32.9 dB per view. What remains is resampling, not geometry: the panorama is resampled
// bicubically while Cycles filtered each view pixel itself, and the checker floor aliases at grazing angles. 27 dB
// leaves that margin while a geometric mistake fails: swapping the eyes (_L read as e = +1) drops the mean to 12 dB.
constexpr double kMinPsnr = 27.0;
// Geometry with two refinement steps (measured median 0.003%, p90 0.015%): the merged distance is the truth's to
// float precision away from silhouettes; forgetting Cycles' ring-centre conversion alone costs r²/2d² ≈ 0.2% at 3 m.
constexpr double kMaxRefinedDistanceError = 5e-4;
// Without refinement the splat's nearest-in-footprint depth is biased near (measured median 0.9%; the built-in scenes
// show the same at this resolution).
constexpr double kMaxDistanceError = 0.02;
// Pixels where one of the two sees the sky and the other an object: silhouettes, one pixel wide (measured 0.5–1.4%).
constexpr double kMaxFarFieldMismatch = 0.03;

TEST_F(BlenderViews, SosvrMatchesCyclesAtEveryPose) {
  RenderSettings settings;
  settings.refineIterations = 2;
  for (const ViewQuality& q : evaluate(settings)) {
    EXPECT_GT(q.psnr, kMinPsnr);
    EXPECT_LT(q.distanceErrorMedian, kMaxRefinedDistanceError);
    EXPECT_LT(q.farFieldMismatch, kMaxFarFieldMismatch);
  }
  EXPECT_NO_GL_ERROR();
}

TEST_F(BlenderViews, DefaultSettingsStayCloseWithoutRefinement) {
  const std::vector<ViewQuality> views = evaluate(RenderSettings{});
  for (const ViewQuality& q : views) {
    EXPECT_GT(q.psnr, kMinPsnr);
    EXPECT_LT(q.distanceErrorMedian, kMaxDistanceError);
  }
  EXPECT_NO_GL_ERROR();
}

}  // namespace
}  // namespace sosvr
