#pragma once
// Where this driver rasterizes a point, against OpenGL ES 3.0.6 section 3.4.1 (a point of size s at window position
// (x, y) covers the pixels whose centres lie in the square of side s about it). Conformant drivers (llvmpipe) put it
// there; Mesa 22.3's softpipe turns wide points into quads biased by 1/8 px (+x, -y), so about one point in five
// covers a neighbouring pixel and the splat keeps other nearest samples than the CPU reference
// (docs/portability.md). The splat adds the measured offset to its points' positions: zero, and so exact, on a
// conformant driver.
#include <glm/vec2.hpp>

#include "sosvr/gles/program.hpp"
#include "sosvr/gles/render_target.hpp"
#include "sosvr/gles/vertex_array.hpp"

namespace sosvr::gles {

/// One point at a time into a 16x16 target (point_probe.vert), bound on construction (callers save and restore
/// what was bound: SavedBindings): which pixels it covers.
class PointProbe {
 public:
  static constexpr int kSize = 16;
  struct Covered {
    int column = kSize, row = kSize;  ///< the first covered column and row (kSize: none)
    int pixels = 0;
  };
  PointProbe();
  /// A point of `size` at window position `position`.
  Covered draw(glm::vec2 position, float size);

 private:
  VertexArray vao_;
  RenderTarget target_;
  Program program_;
};

/// The window-space offset that makes this driver's points cover the pixels the rule gives: measured by bisection
/// (to 1/1024 px) on where a one-pixel point's covered column and row step, rounded to 1/256 px, and (0, 0) within
/// 1/256 px of the rule. About 20 one-point draws and 16x16 readbacks; restores the framebuffer, viewport and program.
glm::vec2 measurePointRasterOffset();

}  // namespace sosvr::gles
