#include "sosvr/gles/framebuffer.hpp"

#include <cstdio>
#include <vector>

#include "sosvr/gles/debug.hpp"
#include "sosvr/gles/gl_error.hpp"

namespace sosvr::gles {

Renderbuffer::Renderbuffer() {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  handle_ = Handle<RenderbufferDeleter>(id);
}

Renderbuffer& Renderbuffer::allocate(GLenum internalFormat, int width, int height) {
  glBindRenderbuffer(GL_RENDERBUFFER, id());
  glRenderbufferStorage(GL_RENDERBUFFER, internalFormat, width, height);
  return *this;
}

Renderbuffer& Renderbuffer::setLabel(std::string_view label) {
  setObjectLabel(GL_RENDERBUFFER, id(), label);
  return *this;
}

std::string framebufferStatusName(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_COMPLETE: return "GL_FRAMEBUFFER_COMPLETE";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS: return "GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    default: {
      char buffer[16];
      std::snprintf(buffer, sizeof buffer, "0x%04X", status);
      return buffer;
    }
  }
}

Framebuffer::Framebuffer() {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  handle_ = Handle<FramebufferDeleter>(id);
}

void Framebuffer::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, id()); }

Framebuffer& Framebuffer::attach(GLenum attachment, const Texture2D& texture, int level) {
  bind();
  glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture.id(), level);
  return *this;
}

Framebuffer& Framebuffer::attachForeign(GLenum attachment, GLuint texture) {
  bind();
  glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture, 0);
  return *this;
}

Framebuffer& Framebuffer::attach(GLenum attachment, const Renderbuffer& renderbuffer) {
  bind();
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffer.id());
  return *this;
}

Framebuffer& Framebuffer::setDrawBuffers(std::initializer_list<GLenum> attachments) {
  bind();
  const std::vector<GLenum> list(attachments);
  glDrawBuffers(static_cast<GLsizei>(list.size()), list.data());
  return *this;
}

GLenum Framebuffer::status() const {
  bind();
  return glCheckFramebufferStatus(GL_FRAMEBUFFER);
}

void Framebuffer::requireComplete(std::string_view what) const {
  const GLenum s = status();
  if (s != GL_FRAMEBUFFER_COMPLETE) throw GlError(std::string(what) + ": framebuffer " + framebufferStatusName(s));
}

Framebuffer& Framebuffer::setLabel(std::string_view label) {
  setObjectLabel(GL_FRAMEBUFFER, id(), label);
  return *this;
}

}  // namespace sosvr::gles
