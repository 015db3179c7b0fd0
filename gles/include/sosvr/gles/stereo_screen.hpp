#pragma once
// Both eyes side by side on one screen, as Cardboard's RenderEyeToDisplay draws them: it owns each eye's mesh (the
// lens's distortion mesh, or the pass-through quad for a window without lenses), the clear, and the half-screen
// viewports. The screen is a window's default framebuffer or a texture standing for a headset's panel.
#include <array>
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

#include "sosvr/gles/distortion_pass.hpp"
#include "sosvr/gles/framebuffer.hpp"

namespace sosvr::gles {

/// Where the screen is: `framebuffer` (nullptr: the window's default framebuffer, 0) of width × height.
struct ScreenTarget {
  const Framebuffer* framebuffer = nullptr;
  int width = 0, height = 0;

  /// A window stores values as written and shows row 0 at the bottom: the pass encodes sRGB and flips. An sRGB8
  /// texture encodes by itself and is read back as an image (row 0 at the top).
  bool window() const { return framebuffer == nullptr; }
};

class StereoScreen {
 public:
  /// Both eyes pass through (no lenses) until setLensMesh. Throws GlError with the driver's log on failure.
  StereoScreen();

  /// Eye `side` (0 left, 1 right) through its lens: eight floats per vertex and triangle indices, as
  /// DistortionPass::upload takes them (hmd::DistortionMesh::vertexFloats and indices).
  void setLensMesh(int side, std::span<const float> vertices, std::span<const uint32_t> indices);

  /// The whole screen in one colour (linear for a texture target; for a window, the value stored).
  void clear(const ScreenTarget& screen, const glm::vec3& colour) const;
  /// Eye `side`'s image (an sRGB8 texture) through its mesh into its half of the screen.
  void drawEye(const ScreenTarget& screen, int side, const Texture2D& eye) const;
  /// `image` (sRGB8, row 0 at the top) undistorted into the screen rectangle at (x, y) from the top left, width × height.
  void drawImage(const ScreenTarget& screen, const Texture2D& image, int x, int y, int width, int height) const;

 private:
  DistortionPass pass_;
  std::array<DistortionPass::Mesh, 2> meshes_;
  DistortionPass::Mesh passThrough_;
};

}  // namespace sosvr::gles
