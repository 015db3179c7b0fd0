#include "sosvr/gles/texture.hpp"

#include <algorithm>

#include "sosvr/gles/debug.hpp"

namespace sosvr::gles {

Texture2D::Texture2D() {
  GLuint id = 0;
  glGenTextures(1, &id);
  handle_ = Handle<TextureDeleter>(id);
}

Texture2D& Texture2D::allocate(GLenum internalFormat, int width, int height, int levels) {
  bind(0);
  glTexStorage2D(GL_TEXTURE_2D, levels, internalFormat, width, height);
  width_ = width;
  height_ = height;
  internalFormat_ = internalFormat;
  levels_ = levels;
  return *this;
}

Texture2D& Texture2D::setImage(int level, GLenum format, GLenum type, const void* pixels) {
  bind(0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, level, 0, 0, std::max(1, width_ >> level), std::max(1, height_ >> level), format,
                  type, pixels);
  return *this;
}

Texture2D& Texture2D::setFilter(GLenum minFilter, GLenum magFilter) {
  bind(0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(magFilter));
  return *this;
}

Texture2D& Texture2D::setWrap(GLenum wrapS, GLenum wrapT) {
  bind(0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrapS));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrapT));
  return *this;
}

Texture2D& Texture2D::setLabel(std::string_view label) {
  setObjectLabel(GL_TEXTURE, id(), label);
  return *this;
}

void Texture2D::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_2D, id());
}

}  // namespace sosvr::gles
