#pragma once
// The merged distance as a depth image for an OpenXR depth layer (submit_depth.frag): an infinite-far projection's
// window depth, written through gl_FragDepth with the depth test off (GL_ALWAYS).
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/gles/program_variants.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/texture.hpp"

namespace sosvr::gles {

class DepthSubmitPass {
 public:
  /// Draws into `target` (a framebuffer whose only attachment is a depth image of `target`'s size), reading the
  /// merge's `distance` of an eye with field of view `fov`; rows in `order`.
  void draw(const Texture2D& distance, const RenderTarget& target, const Fov& fov, float nearZ, RowOrder order);

 private:
  struct Bound {
    explicit Bound(Program p)
        : program(std::move(p)),
          distance(program, "uDistance"),
          tangents(program, "uTangents"),
          size(program, "uSize"),
          nearZ(program, "uNear") {}
    Program program;
    Uniform<int> distance;
    Uniform<glm::vec4> tangents;
    Uniform<glm::vec2> size;
    Uniform<float> nearZ;
  };
  ProgramVariants<Bound> depth_{"fullscreen.vert", "submit_depth.frag"};
};

}  // namespace sosvr::gles
