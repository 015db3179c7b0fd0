#pragma once
// A texture and the framebuffer that renders into it, and what such targets cost in memory.
#include <cstddef>
#include <cstdint>

#include "sosvr/gles/framebuffer.hpp"
#include "sosvr/gles/texture.hpp"

namespace sosvr::gles {

/// How an output image's rows are stored: row 0 the image's top (sosvr's images, the default), or GL's order, row 0
/// at the bottom (what an OpenXR runtime reads from a GLES swapchain image).
enum class RowOrder { TopDown, BottomUp };

struct RenderTarget {
  Texture2D texture{NoCreate};
  Framebuffer framebuffer{NoCreate};
  int width = 0, height = 0;

  /// Bytes of the texture (0 when empty).
  std::size_t bytes() const;
  std::uint64_t pixels() const { return static_cast<std::uint64_t>(width) * height; }
};

/// Binds `target` with a viewport over all of it and draws the full-screen triangle (fullscreen.vert) with the
/// program in use.
void drawFullscreenInto(const RenderTarget& target);

/// A `format` texture of width × height (clamped, `filter`ed) with a complete framebuffer on it; throws GlError.
RenderTarget makeRenderTarget(GLenum format, int width, int height, const char* label, GLenum filter = GL_NEAREST);

/// Bytes per texel of a sized internal format the renderer allocates (colour, depth or stencil); throws GlError for
/// any other, so that memory is never guessed.
std::size_t bytesPerTexel(GLenum internalFormat);

}  // namespace sosvr::gles
