#pragma once
// Screens shown inside the headset (the study's rating screen): an image on a flat panel in the world, rendered
// per eye with the eye's own camera, so that it is in stereo and stays put while the head moves. The output is an
// eye image like the renderer's (sRGB8, row 0 the top), for the same distortion and present path.
#include <glm/glm.hpp>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/sos_uniforms.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

/// A rectangle in the world: its centre and half extents along its rows (right) and towards its top row (up).
struct WorldPanel {
  glm::dvec3 centre{0.0, 0.0, -1.5};
  glm::dvec3 halfRight{0.8, 0.0, 0.0};
  glm::dvec3 halfUp{0.0, 0.45, 0.0};
};

/// Uploads a linear image as an sRGB8 texture (row 0 first), bilinear, clamped: what a panel shows.
Texture2D uploadPanelImage(const ColorImage& image);

class PanelPass {
 public:
  /// Builds the program; throws GlError with the driver's log on failure.
  PanelPass();

  /// Renders what `eye` sees of `panel` showing `image`, `background` (linear) around it.
  void render(const EyeCamera& eye, const WorldPanel& panel, const Texture2D& image, glm::vec3 background);
  /// The last render's output, sized as its eye.
  const Texture2D& outputTexture() const { return target_.texture; }
  const RenderTarget& target() const { return target_; }

 private:
  Program program_;
  EyeRayUniforms eye_;
  Uniform<glm::vec3> centre_, halfRight_, halfUp_, background_;
  Uniform<int> panel_;
  VertexArray vao_{NoCreate};
  RenderTarget target_;
};

}  // namespace sosvr::gles
