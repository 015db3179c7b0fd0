#pragma once
// 1a. The forward depth warp: one point per (downsampled) depth sample of a panorama's tiles that can reach the eye
// (every sample of the tiles holding a depth edge, with EdgeDensity::Full), sized as core's splatPointSize and grown
// by the closing radius (the closing's min filter is this depth test),
// into the splat target: packed (this hypothesis's channel of the RGBA32F target) or sequential (the depth buffer
// alone).
#include <cstdint>
#include <string>
#include <vector>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/count_reduction.hpp"
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/eye_targets.hpp"
#include "sosvr/gles/fragment_counter.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/program_variants.hpp"
#include "sosvr/gles/sos_uniforms.hpp"
#include "sosvr/gles/tile_culling.hpp"

namespace sosvr::gles {

class SplatPass {
 public:
  /// Builds the variant `expected` uses; throws GlError with the driver's log on failure.
  SplatPass(const GpuSosDataset& dataset, const RenderSettings& expected);

  /// What one hypothesis's splat drew.
  struct Result {
    StageWork work;  ///< fragments only when counted
    TileSelection tiles;      ///< at the settings' depth downsampling
    TileSelection edgeTiles;  ///< at every sample: those of the tiles holding a depth edge (EdgeDensity::Full)
  };

  /// Splats panorama `k` as hypothesis `slot` into `targets.splat` for `eye` (the internal eye; the target is its
  /// binned twin with the guard band). Slot 0 of a packed target clears every channel first. With `counter`, the same
  /// points are drawn once more into it, so the result counts the fragments they rasterize.
  Result draw(EyeTargets& targets, const EyeCamera& eye, int k, int slot, const RenderSettings& s, double farDistance,
              FragmentCounter* counter = nullptr, CountReduction* reduction = nullptr);

  /// Builds the sample lists a splat with `s` draws from, for every panorama, ahead of the first draw (which would
  /// otherwise build them).
  void buildLists(const RenderSettings& s) const;

 private:
  /// Where a splat of panorama k with `s` takes its ids: the edge split's two lists (edge density full), or its
  /// finite samples listed, or neither (every id of the drawn tiles). Built on first use.
  struct Lists {
    const GpuDepthEdges* split = nullptr;
    const SampleList* finite = nullptr;
  };
  Lists listsFor(int k, const RenderSettings& s) const;

  struct Bound {
    explicit Bound(Program p);
    Program program;
    SosGeometryUniforms sos;
    DepthDecodingUniform depthDecoding;
    Uniform<glm::vec2> panorama;
    Uniform<int> depth, factor, tileSize, tilesX, skipFar;
    Uniform<glm::ivec2> depthSize, sampleGrid;
    Uniform<glm::mat3> worldToEye;
    Uniform<glm::vec3> eyePosition;
    Uniform<glm::vec4> tangents;
    Uniform<glm::vec2> size, offset;
    Uniform<float> farDistance, maxPointSize, grow;
    Uniform<int> pointBase;
    Uniform<glm::vec2> rasterOffset;
  };
  std::vector<std::string> defines(SplatTargets targets, bool onePixel = false) const;
  const Bound& prepare(ProgramVariants<Bound>& variants, SplatTargets targets, const EyeCamera& binned, float guard, int k,
                       const TileGrid& grid, const RenderSettings& s, double farDistance, bool onePixel = false);
  static void setGrid(const Bound& b, const TileGrid& grid);

  const GpuSosDataset& dataset_;
  std::vector<std::string> datasetDefines_;
  glm::vec2 rasterOffset_;  // measurePointRasterOffset, once: (0, 0) on a conformant driver
  ProgramVariants<Bound> splat_{"splat.vert", "splat.frag"};
  ProgramVariants<Bound> count_{"splat.vert", "count_fragment.frag"};  // fragments, and with ONE_PIXEL the points
};

}  // namespace sosvr::gles
