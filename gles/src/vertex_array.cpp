#include "sosvr/gles/vertex_array.hpp"

#include "sosvr/gles/debug.hpp"

namespace sosvr::gles {

VertexArray::VertexArray() {
  GLuint id = 0;
  glGenVertexArrays(1, &id);
  handle_ = Handle<VertexArrayDeleter>(id);
}

VertexArray& VertexArray::setLabel(std::string_view label) {
  setObjectLabel(GL_VERTEX_ARRAY_KHR, id(), label);
  return *this;
}

}  // namespace sosvr::gles
