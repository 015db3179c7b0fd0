#pragma once
// 2. Backward lookup and merge (lookup_merge.frag), one program per class of eye pixels under the stencil the closing
// wrote: far field (no hypothesis holds a distance: candidates read by direction) and the rest (the whole merge).
#include <array>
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

namespace sosvr::gles {

class MergePass {
 public:
  /// Builds the variants `expected` uses; throws GlError with the driver's log on failure.
  MergePass(const GpuSosDataset& dataset, const RenderSettings& expected);

  /// Merges the hypotheses of panoramas `chosen` (slot order) into targets.merge for `eye`. With a counter, each
  /// class's pixels are counted from the stencil its draw tests, so the work's fragments are exact; without, they
  /// are left 0.
  StageWork draw(EyeTargets& targets, const EyeCamera& eye, const RenderSettings& s, const std::vector<int>& chosen,
                 double farDistance, FragmentCounter* counter = nullptr, CountReduction* reduction = nullptr);

 private:
  struct Bound {
    explicit Bound(Program p);
    Program program;
    SosGeometryUniforms sos;
    EyeRayUniforms eye;
    DepthDecodingUniform depthDecoding;
    Uniform<glm::vec3> eyePosition;
    std::array<Uniform<glm::vec2>, 4> panorama;
    std::array<Uniform<int>, 4> color, depth;
    Uniform<int> hypotheses, skipFar;
    Uniform<float> beta, tolerance, farDistance;
  };
  std::vector<std::string> defines(const RenderSettings& s, const char* mergeClass) const;

  /// Throws sosvr::Error where the settings' footprint needs colour levels the dataset does not hold.
  void requireColorLevels(const RenderSettings& s) const;

  const GpuSosDataset& dataset_;
  std::vector<std::string> datasetDefines_;
  ProgramVariants<Bound> variants_{"fullscreen.vert", "lookup_merge.frag"};
};

}  // namespace sosvr::gles
