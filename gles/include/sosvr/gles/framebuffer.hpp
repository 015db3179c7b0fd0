#pragma once
// Framebuffer and renderbuffer objects, move-only.
#include <initializer_list>
#include <string>
#include <string_view>

#include "sosvr/gles/handle.hpp"
#include "sosvr/gles/texture.hpp"

namespace sosvr::gles {

struct FramebufferDeleter {
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferDeleter {
  static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};

/// A renderbuffer with allocated storage; `Renderbuffer{NoCreate}` is empty.
class Renderbuffer {
 public:
  Renderbuffer();
  explicit Renderbuffer(NoCreateT) noexcept {}
  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  Renderbuffer& allocate(GLenum internalFormat, int width, int height);
  Renderbuffer& setLabel(std::string_view label);

 private:
  Handle<RenderbufferDeleter> handle_;
};

/// "GL_FRAMEBUFFER_COMPLETE", "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT" etc.
std::string framebufferStatusName(GLenum status);

/// A framebuffer object; `Framebuffer{NoCreate}` is empty.
class Framebuffer {
 public:
  Framebuffer();
  explicit Framebuffer(NoCreateT) noexcept {}
  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }

  /// Binds to GL_FRAMEBUFFER (draw and read).
  void bind() const;
  Framebuffer& attach(GLenum attachment, const Texture2D& texture, int level = 0);
  Framebuffer& attach(GLenum attachment, const Renderbuffer& renderbuffer);
  /// Attaches a 2D texture this program does not own (an OpenXR swapchain image, by GL name).
  Framebuffer& attachForeign(GLenum attachment, GLuint texture);
  /// glDrawBuffers over the listed attachments, in order.
  Framebuffer& setDrawBuffers(std::initializer_list<GLenum> attachments);
  /// glCheckFramebufferStatus of this framebuffer (bound).
  GLenum status() const;
  /// Throws GlError naming `what` and the status unless complete.
  void requireComplete(std::string_view what) const;
  Framebuffer& setLabel(std::string_view label);

 private:
  Handle<FramebufferDeleter> handle_;
};

}  // namespace sosvr::gles
