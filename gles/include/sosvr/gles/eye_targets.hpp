#pragma once
// The render targets of one eye, owned in one place and handed to the passes: allocated for a layout (sizes and splat
// layout) and kept while it holds, so a steady stream of frames allocates nothing.
#include <cstddef>
#include <vector>

#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/texture.hpp"

namespace sosvr::gles {

/// The sizes one eye renders at: the internal eye (eye-scaled), the binned splat target around it (guard band
/// included) and the output.
struct EyeLayout {
  int eyeWidth = 0, eyeHeight = 0;
  int bin = 1;    ///< binned pixels per eye pixel, per axis
  int guard = 0;  ///< binned pixels of guard band on each side
  int outputWidth = 0, outputHeight = 0;
  SplatTargets splatTargets = SplatTargets::Sequential;
  TargetPrecision precision = TargetPrecision::Float;

  bool half() const { return precision == TargetPrecision::Half; }
  GLenum distanceFormat() const { return half() ? GL_RGBA16F : GL_RGBA32F; }  ///< the packed splat and the hypotheses
  GLenum depthFormat() const { return half() ? GL_DEPTH_COMPONENT16 : GL_DEPTH_COMPONENT32F; }

  int binnedWidth() const { return eyeWidth * bin + 2 * guard; }
  int binnedHeight() const { return eyeHeight * bin + 2 * guard; }
  bool scaled() const { return outputWidth != eyeWidth || outputHeight != eyeHeight; }
  bool supersampled() const { return eyeWidth > outputWidth; }  ///< eye scale 2, 3 or 4: reduced before the hole fill
  bool upsampled() const { return scaled() && !supersampled(); }  ///< eye scale below 1: upsampled after it
  int fillWidth() const { return supersampled() ? outputWidth : eyeWidth; }  ///< the size the hole fill works at
  int fillHeight() const { return supersampled() ? outputHeight : eyeHeight; }
  std::size_t eyePixels() const { return static_cast<std::size_t>(eyeWidth) * eyeHeight; }
};

struct EyeTargets {
  /// Allocates what `layout` needs and was not already there (no output of its own while `destination` is set);
  /// throws GlError when the driver refuses a target.
  void ensure(const EyeLayout& layout);
  /// Bytes held, from the formats allocated.
  std::size_t bytes() const;

  EyeLayout layout;
  Texture2D splatDepth{NoCreate};  // binned, depthFormat(), cleared per hypothesis
  RenderTarget splat;              // packed: distanceFormat(), a hypothesis per channel (sequential: depth only)
  Renderbuffer classes{NoCreate};  // STENCIL_INDEX8 at eye size: the merge's pixel classes
  RenderTarget hypotheses;         // distanceFormat(), the closed distance of hypothesis slot k in channel k
  RenderTarget merge;              // RGBA16F colour, a = covered; its framebuffer also writes mergeDistance
  Texture2D mergeDistance{NoCreate};
  RenderTarget reduced;            // supersampled: the merge reduced to the output size (a = coverage), with reducedDistance
  Texture2D reducedDistance{NoCreate};
  std::vector<RenderTarget> pyramid, pulled;  // push-pull levels at the fill size (level 0, the fill's source, never stored)
  RenderTarget composite;          // only when the eye is upsampled (the resolve reads it)
  RenderTarget output;             // sRGB8 at the output size, unless the output goes into `destination`
  const RenderTarget* destination = nullptr;  // the foreign output (an OpenXR swapchain image), for one renderEye
  bool bottomUp = false;                       // the final output's row 0 is the image's bottom row (GL's order)
  bool markHoles = false;                      // holes shown in magenta (SosRenderer::setMarkHoles)

  /// Where the eye's final image goes.
  const RenderTarget& finalOutput() const { return destination ? *destination : output; }
  /// What the hole fill reads: the merge, or a supersampled eye's reduction.
  const RenderTarget& fillSource() const { return layout.supersampled() ? reduced : merge; }
  const Texture2D& fillDistance() const { return layout.supersampled() ? reducedDistance : mergeDistance; }

 private:
  bool allocated_ = false;
};

}  // namespace sosvr::gles
