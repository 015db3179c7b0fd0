#pragma once
// The 6-DoF renderer on GLES 3.0 (DESIGN.md "The rendering pipeline"), per eye: splat each chosen panorama into a
// binned target with points grown by the closing radius (the closing's min filter), then its max filter and the
// reduce to eye pixels in one pass (all hypotheses at once, or one at a time: RenderSettings::splatTargets); the
// lookup and merge, one program per class of eye pixels under the stencil; push-pull hole filling; the sRGB image at
// the output size. Nothing is read back unless asked.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sosvr/core/eye_camera.hpp"
#include "sosvr/core/image.hpp"
#include "sosvr/core/render_settings.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/program_cache.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/stage_timer.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

/// What one eye's render cost and produced.
struct EyeStats {
  std::map<std::string, double> stageMs;  ///< splat, closing, merge, holefill, resolve (only for a scaled eye)
  double holeFraction = 0.0;              ///< of eye pixels, before filling
  double wallMs = 0.0;                    ///< CPU wall time from the first command to the GPU finishing
  int tilesDrawn = 0, tilesCulled = 0, tilesFarField = 0;
  double totalMs() const;
};

class SosRenderer {
 public:
  /// Builds the programs for the dataset's depth format; throws GlError with the driver's log on failure.
  explicit SosRenderer(const GpuSosDataset& dataset);

  /// Renders one eye (its size is the output size). Throws sosvr::Error for invalid settings or a size beyond
  /// GL_MAX_VIEWPORT_DIMS.
  EyeStats renderEye(const EyeCamera& eye, const RenderSettings& settings);

  /// The speed floor for `eye`: one full-screen pass per panorama that samples it once by direction and writes the
  /// eye buffer once. Returns its GPU time in milliseconds.
  double renderFloor(const EyeCamera& eye);

  /// Readbacks of the last renderEye: output colour (linear, from the sRGB8 image), merged distance and hole mask at
  /// the internal (eye-scaled) size.
  ColorImage readColor() const;
  DepthImage readDistance() const;
  std::vector<std::uint8_t> readHoles() const;

  /// The last renderEye's output (sRGB8, row 0 at t = 0 is the image's top row), for passes that follow (distortion).
  const Texture2D& outputTexture() const { return output_.texture; }

  /// How stage times are measured ("timer queries" or "glFinish-bounded").
  const char* timingMethod() const { return timer_->method(); }

  /// Bytes held by render targets (besides the dataset's textures).
  std::size_t targetMemoryBytes() const;

 private:
  std::vector<std::string> mergeDefines(const RenderSettings& settings, const char* mergeClass) const;
  const Program& splatProgram(SplatTargets targets);
  void setDepthDecoding(const Program& program) const;
  void ensureTargets(SplatTargets targets, int eyeWidth, int eyeHeight, int binnedWidth, int binnedHeight, int outputWidth,
                     int outputHeight);
  void drawFullscreen(const RenderTarget& target) const;
  void merge(const EyeCamera& eye, const RenderSettings& s, const std::vector<int>& chosen, double farDistance);
  void fillHoles(const RenderSettings& s, bool scaled);
  double countHoles();

  const GpuSosDataset& dataset_;
  std::vector<std::string> depthDefines_;
  ProgramCache programs_;  // splat, close-reduce, merge and push variants
  Program pull_{NoCreate}, composite_{NoCreate}, resolve_{NoCreate}, count_{NoCreate};
  VertexArray vao_{NoCreate};
  Texture2D splatDepth_{NoCreate};                 // binned, DEPTH_COMPONENT32F, cleared per hypothesis
  RenderTarget splatColor_;                        // packed: RGBA32F distances, a hypothesis per channel (else no colour)
  Renderbuffer classes_{NoCreate};                 // STENCIL_INDEX8 at eye size: the merge's pixel classes
  RenderTarget hypotheses_;                        // RGBA32F, the closed distance of hypothesis slot k in channel k
  RenderTarget mergeColor_;                        // RGBA16F, a = covered; shares a framebuffer with mergeDistance_
  Texture2D mergeDistance_{NoCreate};
  std::vector<RenderTarget> pyramid_, pulled_;     // push-pull levels (level 0 is the merge itself, never stored)
  RenderTarget compositeTarget_, output_;          // the composite only when the eye is scaled
  RenderTarget floorTarget_;                       // written by renderFloor only
  std::vector<RenderTarget> counts_;
  std::unique_ptr<StageTimer> timer_;
  int outputWidth_ = 0, outputHeight_ = 0;
  int largestPoint_ = 1;  // GL_ALIASED_POINT_SIZE_RANGE's upper end
};

}  // namespace sosvr::gles
