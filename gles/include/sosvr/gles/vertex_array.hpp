#pragma once
// A vertex array object, move-only. Attribute-less draws (gl_VertexID) still need one bound in GLES 3.
#include <string_view>

#include "sosvr/gles/handle.hpp"

namespace sosvr::gles {

struct VertexArrayDeleter {
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};

/// A vertex array object; `VertexArray{NoCreate}` is empty.
class VertexArray {
 public:
  VertexArray();
  explicit VertexArray(NoCreateT) noexcept {}
  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  void bind() const { glBindVertexArray(id()); }
  VertexArray& setLabel(std::string_view label);

 private:
  Handle<VertexArrayDeleter> handle_;
};

}  // namespace sosvr::gles
