#pragma once
// Pixels a headset's lens never shows are not shaded (OpenXR's hidden triangle mesh): the triangles raise the
// stencil's kHiddenBit (stencil_bits.hpp) before the closing, which the closing and the merge then leave alone, and
// are filled covered black after the merge. Every other pixel's closing and merge are the same as without them.
#include <span>

#include <glm/vec2.hpp>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/buffer.hpp"
#include "sosvr/gles/eye_targets.hpp"
#include "sosvr/gles/program_variants.hpp"
#include "sosvr/gles/stencil_bits.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

/// How far beyond the pixels a display samples the renderer must still shade the eye, in output pixels, so that no
/// sampled pixel changes: the hole fill's first three pyramid levels (8 pixels) and, at an eye scale below 1, the
/// resolve's bicubic reach (2 internal pixels).
double hiddenAreaMarginPixels(const RenderSettings& settings);

/// One view's hidden triangles on the GPU, uploaded once (when the runtime gives or changes the mask), move-only.
class HiddenArea {
 public:
  HiddenArea() = default;  ///< none
  /// Triangles (three vertices each) on the view's z = −1 plane: (tan of the angle right, tan of the angle up).
  /// Throws sosvr::Error for a partial triangle or a non-finite vertex.
  explicit HiddenArea(std::span<const glm::vec2> triangles);
  bool empty() const { return vertexCount_ == 0; }

 private:
  friend class HiddenAreaPass;
  VertexArray vao_{NoCreate};
  Buffer vertices_{NoCreate};
  GLsizei vertexCount_ = 0;
};

class HiddenAreaPass {
 public:
  /// Raises kHiddenBit in the pixel classes under `area` (after the closing's clear, before its draw).
  void markStencil(const EyeTargets& targets, const Fov& fov, const HiddenArea& area);
  /// The hidden pixels of the merge: covered black, no distance (after the merge).
  void fillMerge(const EyeTargets& targets, const Fov& fov, const HiddenArea& area);

 private:
  struct Bound {
    explicit Bound(Program p) : program(std::move(p)), tangents(program, "uTangents") {}
    Program program;
    Uniform<glm::vec4> tangents;
  };
  void draw(const RenderTarget& target, const Fov& fov, const HiddenArea& area);

  ProgramVariants<Bound> program_{"hidden_area.vert", "hidden_area.frag"};
};

}  // namespace sosvr::gles
