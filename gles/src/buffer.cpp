#include "sosvr/gles/buffer.hpp"

#include "sosvr/gles/debug.hpp"

namespace sosvr::gles {

Buffer::Buffer() {
  GLuint id = 0;
  glGenBuffers(1, &id);
  handle_ = Handle<BufferDeleter>(id);
}

void Buffer::setData(GLenum target, std::span<const std::byte> data, GLenum usage) {
  glBindBuffer(target, id());
  glBufferData(target, static_cast<GLsizeiptr>(data.size()), data.data(), usage);
}

Buffer& Buffer::setLabel(std::string_view label) {
  setObjectLabel(GL_BUFFER_KHR, id(), label);
  return *this;
}

}  // namespace sosvr::gles
