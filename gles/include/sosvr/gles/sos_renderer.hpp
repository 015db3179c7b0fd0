#pragma once
// The 6-DoF renderer on GLES 3.0 (DESIGN.md "The rendering pipeline"), per eye, as passes over one eye's targets:
// splat each chosen panorama with points grown by the closing radius (the closing's min filter), the closing's max
// filter and the reduce to eye pixels (all hypotheses at once, or one at a time: RenderSettings::splatTargets), the
// lookup and merge under the stencil's pixel classes, push-pull hole filling with the composite, and the resolve for
// a scaled eye. Nothing is read back unless asked.
#include <cstdint>
#include <memory>
#include <vector>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/closing_pass.hpp"
#include "sosvr/gles/count_reduction.hpp"
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/eye_targets.hpp"
#include "sosvr/gles/fragment_counter.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/hidden_area_pass.hpp"
#include "sosvr/gles/hole_fill_pass.hpp"
#include "sosvr/gles/merge_pass.hpp"
#include "sosvr/gles/resolve_pass.hpp"
#include "sosvr/gles/splat_pass.hpp"
#include "sosvr/gles/stage_timer.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

class SosRenderer {
 public:
  /// Builds the programs `expected` uses for the dataset's depth format (other settings compile their variants on
  /// first use); throws GlError with the driver's log on failure.
  explicit SosRenderer(const GpuSosDataset& dataset, const RenderSettings& expected = {});

  /// Renders one eye (its size is the output size). Throws sosvr::Error for invalid settings or a size beyond
  /// GL_MAX_VIEWPORT_DIMS.
  EyeStats renderEye(const EyeCamera& eye, const RenderSettings& settings);
  /// As renderEye, with the output written straight into `destination` (a complete framebuffer on an sRGB8 colour
  /// image of the eye's size, such as an OpenXR swapchain image) instead of the renderer's own, its rows in `order`;
  /// readColor then reads `destination` (top row first), so it must outlive that.
  EyeStats renderEye(const EyeCamera& eye, const RenderSettings& settings, const RenderTarget& destination, RowOrder order);

  /// Builds what renderEye with `settings` would build from the dataset on its first frame (the splat's sample lists),
  /// so that GpuSosDataset::memoryBytes already counts it and the first frame costs what the next ones do.
  void prepare(const RenderSettings& settings) const { splat_.buildLists(settings); }

  /// With `on`, renderEye also counts each stage's work (EyeStats::work): the splat's points are drawn a second time
  /// into a fragment counter and the merge's classes are counted, so its stage times are not the frame's. Throws
  /// sosvr::Error where the driver cannot count (FragmentCounter::supported).
  void setCountWork(bool on);

  /// Pixels a headset's lens never shows, for the renderEye calls that follow (nullptr: none; the area must outlive
  /// them): OpenXR's hidden triangle mesh (XR_KHR_visibility_mask), or what a lens mesh never samples
  /// (hmd::visibilityMask). Those pixels are neither closed nor merged and come out black; they are not holes, and
  /// weigh nothing in the fill of holes near them.
  void setHiddenArea(const HiddenArea* area) { hiddenArea_ = area; }

  /// With `on`, holes are shown in magenta instead of filled (a viewer's display option: the hole fraction and the
  /// distances are unchanged).
  void setMarkHoles(bool on) { targets_.markHoles = on; }

  /// Readbacks of the last renderEye: output colour (linear, from the sRGB8 image), merged distance and hole mask at
  /// the internal (eye-scaled) size.
  ColorImage readColor() const;
  DepthImage readDistance() const;
  std::vector<std::uint8_t> readHoles() const;

  /// The last renderEye's own output (sRGB8, row 0 at t = 0 is the image's top row), for passes that follow
  /// (distortion); empty after a renderEye into a destination.
  const Texture2D& outputTexture() const { return targets_.output.texture; }

  /// The last renderEye's merged distance (R32F at the eye-scaled size, kNoDistance where none), for passes that
  /// follow (the depth an OpenXR layer submits).
  const Texture2D& distanceTexture() const { return targets_.mergeDistance; }

  /// How stage times are measured ("timer queries" or "glFinish-bounded").
  const char* timingMethod() const { return timer_->method(); }
  bool usesTimerQueries() const { return timer_->usesTimerQueries(); }

  /// Bytes held by render targets (besides the dataset's textures).
  std::size_t targetMemoryBytes() const;

 private:
  EyeLayout layoutFor(const EyeCamera& outputEye, const EyeCamera& eye, const RenderSettings& s) const;
  EyeStats render(const EyeCamera& outputEye, const RenderSettings& s, const RenderTarget* destination, RowOrder order);

  const GpuSosDataset& dataset_;
  SplatPass splat_;
  ClosingPass closing_;
  MergePass merge_;
  HoleFillPass holeFill_;
  ResolvePass resolve_;
  HiddenAreaPass hiddenAreaPass_;
  const HiddenArea* hiddenArea_ = nullptr;
  CountReduction counts_;
  std::unique_ptr<FragmentCounter> fragmentCounter_;  // only while counting work
  EyeTargets targets_;
  VertexArray vao_;
  std::unique_ptr<StageTimer> timer_;
  int largestPoint_ = 1;  // GL_ALIASED_POINT_SIZE_RANGE's upper end
};

}  // namespace sosvr::gles
