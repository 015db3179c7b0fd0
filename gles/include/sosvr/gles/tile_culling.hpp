#pragma once
// Which panorama tiles can change a pixel of an eye: a conservative bounding sphere per tile against the eye frustum
// (widened by the splat guard band), and far-field tiles (every sample beyond the far-field distance) left to the
// lookup pass. Consecutive visible tiles become one draw range.
#include <functional>
#include <vector>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/geometry/sos_mapping.hpp"
#include "sosvr/gles/gpu_dataset.hpp"

namespace sosvr::gles {

/// A range of tiles [first, first + count) in the tile order of the splat shader.
struct TileRun {
  int first = 0;
  int count = 0;
};

struct TileSelection {
  std::vector<TileRun> runs;
  int drawnTiles = 0;
  int culledByFrustum = 0;
  int skippedFarField = 0;
  int emptyTiles = 0;  ///< no finite sample at all (always skipped: nothing to splat)
};

/// `binnedEye` is the splat target's camera; `guardPixels` the band around it that splats may reach. `include`, when
/// given, keeps only the tiles (by index in `grid`) it accepts; the others are neither drawn nor counted.
TileSelection selectTiles(const SosParams& params, PanoramaId id, const TileGrid& grid, int depthWidth, int depthHeight,
                          const EyeCamera& binnedEye, double guardPixels, bool cullFrustum, bool skipFarField,
                          double farDistance, const std::function<bool(int)>& include = {});

}  // namespace sosvr::gles
