#pragma once
// An immutable-storage 2D texture (glTexStorage2D), move-only.
#include <string_view>

#include "sosvr/gles/handle.hpp"

namespace sosvr::gles {

struct TextureDeleter {
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};

/// A 2D texture with immutable storage; `Texture2D{NoCreate}` is empty and needs no context.
class Texture2D {
 public:
  Texture2D();
  explicit Texture2D(NoCreateT) noexcept {}

  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  GLuint release() { return handle_.release(); }
  int width() const { return width_; }
  int height() const { return height_; }
  GLenum internalFormat() const { return internalFormat_; }
  int levels() const { return levels_; }

  /// Allocates `levels` levels of `internalFormat` (leaves the texture bound to unit 0's GL_TEXTURE_2D).
  Texture2D& allocate(GLenum internalFormat, int width, int height, int levels = 1);
  /// Uploads a whole level from tightly packed rows.
  Texture2D& setImage(int level, GLenum format, GLenum type, const void* pixels);
  /// Minification and magnification filters, e.g. GL_NEAREST or GL_LINEAR.
  Texture2D& setFilter(GLenum minFilter, GLenum magFilter);
  Texture2D& setWrap(GLenum wrapS, GLenum wrapT);
  Texture2D& setLabel(std::string_view label);
  /// Binds to texture unit `unit`.
  void bind(int unit) const;

 private:
  Handle<TextureDeleter> handle_;
  int width_ = 0;
  int height_ = 0;
  GLenum internalFormat_ = 0;
  int levels_ = 0;
};

}  // namespace sosvr::gles
