#pragma once
// A GL buffer object (move-only; see handle.hpp).
#include <cstddef>
#include <span>
#include <string_view>

#include "sosvr/gles/handle.hpp"

namespace sosvr::gles {

struct BufferDeleter {
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};

/// A buffer object; `Buffer{NoCreate}` is empty and needs no context.
class Buffer {
 public:
  Buffer();
  explicit Buffer(NoCreateT) noexcept {}

  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  GLuint release() { return handle_.release(); }

  /// glBufferData through `target` (bound, then left bound).
  void setData(GLenum target, std::span<const std::byte> data, GLenum usage = GL_STATIC_DRAW);
  Buffer& setLabel(std::string_view label);

 private:
  Handle<BufferDeleter> handle_;
};

}  // namespace sosvr::gles
