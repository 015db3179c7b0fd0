#pragma once
// The 6-DoF renderer on GLES 3.0 (DESIGN.md "The rendering pipeline"), per eye: splat each chosen panorama into a
// binned distance target, close it, reduce to eye pixels; one fused lookup-and-merge pass; push-pull hole filling;
// resolve to an sRGB image at the output size. Nothing is read back unless asked.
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
#include "sosvr/gles/stage_timer.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

/// What one eye's render cost and produced.
struct EyeStats {
  std::map<std::string, double> stageMs;  ///< splat, closing, merge, holefill, resolve
  double holeFraction = 0.0;              ///< of eye pixels, before filling
  double wallMs = 0.0;                    ///< CPU wall time from the first command to the GPU finishing
  int tilesDrawn = 0, tilesCulled = 0, tilesFarField = 0;
  double totalMs() const;
};

/// A texture and the framebuffer that renders into it.
struct RenderTarget {
  Texture2D texture{NoCreate};
  Framebuffer framebuffer{NoCreate};
  int width = 0, height = 0;
};

/// A `format` texture of width × height (clamped, `filter`ed) with a complete framebuffer on it; throws GlError.
RenderTarget makeRenderTarget(GLenum format, int width, int height, const char* label, GLenum filter = GL_NEAREST);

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
  std::vector<std::string> mergeDefines(const RenderSettings& settings) const;
  void ensureTargets(int eyeWidth, int eyeHeight, int binnedWidth, int binnedHeight, int outputWidth, int outputHeight);
  void drawFullscreen(const RenderTarget& target) const;
  double countHoles();

  const GpuSosDataset& dataset_;
  std::vector<std::string> depthDefines_;
  ProgramCache programs_;  // closing and merge variants
  Program splat_{NoCreate}, reduce_{NoCreate};
  Program premultiply_{NoCreate}, push_{NoCreate}, pull_{NoCreate}, composite_{NoCreate}, resolve_{NoCreate}, count_{NoCreate};
  VertexArray vao_{NoCreate};
  Renderbuffer splatDepth_{NoCreate};
  RenderTarget splatA_, splatB_;                   // binned distances (RGBA32F, a hypothesis per channel), ping-pong
  RenderTarget hypotheses_;                        // the four closed distances at eye resolution
  RenderTarget mergeColor_;                        // RGBA16F, a = covered; shares a framebuffer with mergeDistance_
  Texture2D mergeDistance_{NoCreate};
  std::vector<RenderTarget> pyramid_, pulled_;     // push-pull levels
  RenderTarget compositeTarget_, output_;
  RenderTarget floorTarget_;                       // written by renderFloor only
  std::vector<RenderTarget> counts_;
  std::unique_ptr<StageTimer> timer_;
  int outputWidth_ = 0, outputHeight_ = 0;
};

}  // namespace sosvr::gles
