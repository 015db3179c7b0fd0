#include "sosvr/gles/render_target.hpp"

#include <string>

#include "sosvr/gles/gl_error.hpp"

namespace sosvr::gles {

std::size_t bytesPerTexel(GLenum format) {
  switch (format) {
    case GL_R8: case GL_STENCIL_INDEX8: return 1;
    case GL_R16F: case GL_R16UI: case GL_DEPTH_COMPONENT16: return 2;
    case GL_SRGB8: case GL_RGB8: return 3;
    case GL_R32F: case GL_RG16F: case GL_RGBA8: case GL_SRGB8_ALPHA8: case GL_DEPTH_COMPONENT32F: case GL_DEPTH_COMPONENT24:
    case GL_DEPTH24_STENCIL8: return 4;
    case GL_RG32F: case GL_RGBA16F: return 8;
    case GL_RGBA32F: return 16;
    default: throw GlError("bytesPerTexel: format 0x" + std::to_string(format) + " is not one the renderer allocates");
  }
}

std::size_t RenderTarget::bytes() const {
  return texture ? static_cast<std::size_t>(width) * height * bytesPerTexel(texture.internalFormat()) : 0;
}

void drawFullscreenInto(const RenderTarget& target) {
  target.framebuffer.bind();
  glViewport(0, 0, target.width, target.height);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

RenderTarget makeRenderTarget(GLenum format, int width, int height, const char* label, GLenum filter) {
  RenderTarget t;
  t.texture = Texture2D();
  t.texture.allocate(format, width, height).setFilter(filter, filter).setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE).setLabel(label);
  t.framebuffer = Framebuffer();
  t.framebuffer.attach(GL_COLOR_ATTACHMENT0, t.texture).setLabel(label);
  t.framebuffer.requireComplete(label);
  t.width = width;
  t.height = height;
  return t;
}

}  // namespace sosvr::gles
