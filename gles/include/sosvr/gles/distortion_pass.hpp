#pragma once
// Predistortion for a headset's lenses: draws a distortion mesh (built on the CPU by hmd/, uploaded here) into a
// viewport of the bound framebuffer, sampling an eye texture with per-channel coordinates.
#include <cstdint>
#include <span>

#include "sosvr/gles/buffer.hpp"
#include "sosvr/gles/program.hpp"
#include "sosvr/gles/texture.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

class DistortionPass {
 public:
  /// One eye's mesh on the GPU, uploaded once and drawn every frame.
  struct Mesh {
    VertexArray vao{NoCreate};
    Buffer vertices{NoCreate}, indices{NoCreate};
    GLsizei indexCount = 0;
  };

  /// Builds the program; throws GlError with the driver's log on failure.
  DistortionPass();

  /// Eight floats per vertex (x, y in viewport NDC with y up; then u, v for red, green, blue with v from the eye
  /// image's top row) and triangle indices.
  Mesh upload(std::span<const float> vertices, std::span<const uint32_t> indices) const;

  /// The identity mesh: the eye image fills the viewport undistorted (a desktop window, no lenses).
  Mesh uploadPassThrough() const;

  /// Draws `mesh` into the bound framebuffer's viewport (x, y, width, height), sampling `eye` (an sRGB8 texture:
  /// samples are linear) bilinearly. `rowZeroAtTop`: the target is read back as an image (row 0 = the screen's
  /// top); false for a window. `encodeSrgb`: the target stores values as given (a window's framebuffer), so the
  /// shader encodes; an sRGB8 target encodes by itself.
  void draw(const Mesh& mesh, const Texture2D& eye, int x, int y, int width, int height, bool rowZeroAtTop = true,
            bool encodeSrgb = false) const;

 private:
  Program program_;
  Uniform<int> eye_, encodeSrgb_;
  Uniform<float> flipY_;
};

}  // namespace sosvr::gles
