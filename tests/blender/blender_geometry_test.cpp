// The import of Blender's renders checked against geometry that no code of ours produced: a box room rendered by
// Cycles (tools/blender/make_test_room.py). Every panorama pixel, pushed out along its ray by the imported depth, and
// every ground-truth view pixel likewise, must land on a wall. This pins Blender's conventions as the import reads
// them: the Z-up frame and the camera's heading, the equirect's θ/φ and pixel centres, _L as e = −1, the ±λ planes,
// the ray-origin radius (pole merge included), the Z pass measured from the ring centre, the background at 1e10, and
// the perspective camera's asymmetric field of view.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "blender_run.hpp"
#include "core/dataset_test_util.hpp"
#include "sosvr/core/data/blender_import.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"

namespace sosvr {
namespace {

// tools/blender/make_test_room.py: the box in our frame, relative to the camera.
constexpr glm::dvec3 kRoomMin{-2.1, -1.3, -2.5};
constexpr glm::dvec3 kRoomMax{1.7, 1.1, 1.9};

// How far a point is from the box's surface (0 on a wall).
double distanceFromWalls(const glm::dvec3& p) {
  double outside = 0.0, inside = 1e9;
  for (int a = 0; a < 3; ++a) {
    outside = std::max({outside, kRoomMin[a] - p[a], p[a] - kRoomMax[a]});
    inside = std::min({inside, p[a] - kRoomMin[a], kRoomMax[a] - p[a]});
  }
  return outside > 0.0 ? outside : std::max(inside, 0.0);
}

class BlenderRoom : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::haveBlender()) return;
    folder_ = std::filesystem::temp_directory_path() / ("sosvr_blender_room_" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
    const auto views = folder_ / "views.csv";
    std::ofstream(views) << "name,t,px,py,pz,qx,qy,qz,qw\n"
                            "ahead,0,0.05,0.02,-0.03,0,0,0,1\n"
                            "left_down,0,-0.1,-0.05,0.1,-0.0922960,0.7010574,0.0922960,0.7010574\n"
                            "up_right,0,0.12,0.08,0.0,0.2241439,-0.4829629,0.1294095,0.8365163\n";
    // One sample at the pixel centre is enough: the walls are emissive and only geometry is checked.
    failedLog_ = test::renderWithBlender("make_test_room.py", folder_ / "render",
                                         "--size 256x128 --samples 1 --pole-merge 55,80 --views " + views.string() +
                                             " --view-size 96x80 --view-fov=-40,50,35,-45");
  }
  static void TearDownTestSuite() {
    if (!folder_.empty()) std::filesystem::remove_all(folder_);
  }
  void SetUp() override {
    if (!test::haveBlender()) SOSVR_SKIP_UNLESS_REQUIRED(test::kNoBlender);
    ASSERT_EQ(failedLog_, "");
  }
  static std::filesystem::path folder_;
  static std::string failedLog_;
};
std::filesystem::path BlenderRoom::folder_;
std::string BlenderRoom::failedLog_;

// Bound: Cycles intersects in float32 and the depth is stored as float32 (about 1e-7 relative over 4 m, 4e-7 m;
// measured worst 1.0e-6 m); 10 µm leaves room for that while a wrong convention shows at once: a half-pixel shift of
// the 256-column grid (0.7°) moves points about 1 cm off a wall 2 m away, forgetting the ring-centre conversion about
// 1 cm, a swapped eye up to 0.4 m, and Cycles' stale camera under persistent data (a 0.23° roll) 3 cm.
constexpr double kWallTolerance = 1e-5;

TEST_F(BlenderRoom, EveryPanoramaPixelLandsOnAWall) {
  const auto render = folder_ / "render";
  const BlenderRender manifest = readBlenderRender(render);
  EXPECT_EQ(manifest.params.profile, RadiusProfile::PoleMerge);
  EXPECT_NEAR(manifest.params.poleMergeFrom * 180 / M_PI, 55.0, 1e-9);
  const SosDataset dataset = importBlenderSos(render, manifest);
  const PanoramaGrid grid{dataset.depthWidth(), dataset.depthHeight()};
  for (size_t k = 0; k < 4; ++k) {
    double worst = 0.0;
    int worstRow = 0, worstColumn = 0;
    for (int row = 0; row < grid.height; ++row)
      for (int column = 0; column < grid.width; ++column) {
        const double d = dataset.panoramas[k].depth.at(column, row);
        ASSERT_TRUE(std::isfinite(d)) << "the room is closed: no ray escapes";
        const glm::dvec3 p = forwardMap(dataset.manifest.params, kPanoramas[k], grid.azimuth(column + 0.5),
                                        grid.elevation(row + 0.5), 1.0 / d).cartesian();
        const double off = distanceFromWalls(p);
        if (off > worst) worst = off, worstRow = row, worstColumn = column;
      }
    EXPECT_LT(worst, kWallTolerance) << panoramaName(kPanoramas[k]) << ": pixel " << worstColumn << "," << worstRow;
    std::printf("%s: worst %.2e m off a wall\n", std::string(panoramaName(kPanoramas[k])).c_str(), worst);
  }
}

TEST_F(BlenderRoom, EveryViewPixelLandsOnAWall) {
  const auto render = folder_ / "render";
  const BlenderRender manifest = readBlenderRender(render);
  ASSERT_EQ(manifest.views.views.size(), 3u);
  for (size_t k = 0; k < manifest.views.views.size(); ++k) {
    const EyeView view = importBlenderView(render, manifest, k);
    const EyeCamera eye{manifest.views.views[k].pose, manifest.views.camera.fov, manifest.views.camera.width,
                        manifest.views.camera.height};
    double worst = 0.0;
    for (int v = 0; v < eye.height; ++v)
      for (int u = 0; u < eye.width; ++u)
        worst = std::max(worst, distanceFromWalls(eye.pose.position + static_cast<double>(view.distance.at(u, v)) * eye.pixelRay(u, v)));
    EXPECT_LT(worst, kWallTolerance) << manifest.views.views[k].name;
    std::printf("%s: worst %.2e m off a wall\n", manifest.views.views[k].name.c_str(), worst);
  }
}

}  // namespace
}  // namespace sosvr
