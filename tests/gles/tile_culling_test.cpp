// Tile culling must be conservative: a tile it drops holds no sample that lands in the eye or its guard band, or the
// splat would lose points. Checked sample by sample in double precision over eyes that stress the bound: at the
// poles (where a tile's azimuth span is widest), across the azimuth seam, at the viewing volume's edge, with wide and
// asymmetric fields of view, for every radius profile (the rays' origins spread differently over a tile in each).
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "gles/render_fixture.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/core/render/depth_edges.hpp"
#include "sosvr/core/render/splat_tiles.hpp"
#include "sosvr/gles/tile_culling.hpp"
#include "test_numbers.hpp"

namespace sosvr::gles {
namespace {

using test::poseLooking;

using test::kPi;

struct CullingCase {
  const char* what;
  Pose pose;
  Fov fov;
};

std::vector<CullingCase> cases() {
  const Fov square = Fov::symmetricDegrees(90.0, 90.0);
  const Fov wide{-75.0 * kPi / 180.0, 60.0 * kPi / 180.0, 70.0 * kPi / 180.0, -80.0 * kPi / 180.0};
  return {
      {"level, the centre", poseLooking({0.0, 0.0, 0.0}, 0.3, 0.0), square},
      {"the north pole", poseLooking({0.05, 0.02, -0.03}, 1.0, kPi / 2 - 0.05), square},
      {"the south pole, wide", poseLooking({-0.04, -0.05, 0.02}, -2.0, -kPi / 2 + 0.1), wide},
      {"the seam behind", poseLooking({0.0, 0.0, 0.05}, kPi, 0.2), square},
      {"the seam, wide", poseLooking({0.1, 0.0, 0.0}, kPi - 0.4, -0.3), wide},
      {"the volume's edge", poseLooking({0.2, 0.1, 0.0}, kPi / 2, 0.1), wide},
      {"the volume's edge, looking in", poseLooking({0.0, -0.1, -0.2}, 0.0, 0.4), square},
  };
}

TEST(TileCulling, DropsNoTileWithASampleInTheEyeOrItsGuardBand) {
  constexpr int kWidth = 512, kHeight = 256, kEye = 96;
  constexpr double kGuard = 6.0;
  int checked = 0, culled = 0;
  // Both scenes (near cubes among stars; a ground to the horizon) with the default profile, each once with another.
  const std::vector<std::pair<RadiusProfile, const char*>> datasets = {{RadiusProfile::Cosine, "study"},
                                                                      {RadiusProfile::Cosine, "outdoor"},
                                                                      {RadiusProfile::Constant, "study"},
                                                                      {RadiusProfile::PoleMerge, "outdoor"}};
  for (const auto& [profile, sceneName] : datasets) {
    SosParams params;
    params.profile = profile;
    const SosDataset dataset = traceSos(makeBuiltinScene(sceneName), params, kWidth, kHeight, test::traceOptions(1));
    for (const CullingCase& c : cases()) {
      const EyeCamera eye{c.pose, c.fov, kEye, kEye};
      for (int k = 0; k < 4; ++k) {
        const DepthImage& depth = dataset.panoramas[static_cast<size_t>(k)].depth;
        const PanoramaGrid panorama{depth.width, depth.height};
        for (const int factor : {1, 2}) {
          const TileGrid grid = buildTileGrid(depth, factor);
          const TileSelection selection = selectTiles(params, kPanoramas[static_cast<size_t>(k)], grid, depth.width, depth.height, eye,
                                                      kGuard, true, false, std::numeric_limits<double>::infinity());
          std::set<int> drawn;
          for (const TileRun& run : selection.runs)
            for (int t = run.first; t < run.first + run.count; ++t) drawn.insert(t);
          culled += selection.culledByFrustum;
          for (int i = 0; i < grid.samplesY; ++i)
            for (int j = 0; j < grid.samplesX; ++j) {
              const int x = splatTexel(j, factor, depth.width), y = splatTexel(i, factor, depth.height);
              const float d = depth.at(x, y);
              if (!std::isfinite(d)) continue;
              const auto p = eye.project(forwardMap(params, kPanoramas[static_cast<size_t>(k)], panorama.azimuth(x + 0.5),
                                                    panorama.elevation(y + 0.5), 1.0 / d));
              if (!p || p->x < -kGuard || p->y < -kGuard || p->x > kEye + kGuard || p->y > kEye + kGuard) continue;
              ++checked;
              const int tile = (i / kSplatTileSize) * grid.tilesX + j / kSplatTileSize;
              EXPECT_TRUE(drawn.count(tile)) << c.what << ", " << sceneName << ", profile " << radiusProfileName(profile) << ", panorama "
                                             << k << ", depth/" << factor << ": sample (" << x << ", " << y << ") at " << d
                                             << " m lands at (" << p->x << ", " << p->y << ") but its tile was culled";
              if (!drawn.count(tile)) return;  // one line per failure is enough
            }
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(culled, 2000) << "the cases must exercise the culling";
}

}  // namespace
}  // namespace sosvr::gles
