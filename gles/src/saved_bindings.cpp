#include "sosvr/gles/saved_bindings.hpp"

namespace sosvr::gles {

namespace {

GLuint live(GLint name, GLboolean (*isName)(GLuint)) {
  return name != 0 && isName(static_cast<GLuint>(name)) ? static_cast<GLuint>(name) : 0u;
}

}  // namespace

SavedBindings::SavedBindings() {
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer_);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
  glGetIntegerv(GL_VIEWPORT, viewport_);
  depthTest_ = glIsEnabled(GL_DEPTH_TEST);
  blend_ = glIsEnabled(GL_BLEND);
}

SavedBindings::~SavedBindings() {
  glBindFramebuffer(GL_FRAMEBUFFER, live(framebuffer_, glIsFramebuffer));
  glUseProgram(live(program_, glIsProgram));
  glBindVertexArray(live(vertexArray_, glIsVertexArray));
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  if (depthTest_) glEnable(GL_DEPTH_TEST); else glDisable(GL_DEPTH_TEST);
  if (blend_) glEnable(GL_BLEND); else glDisable(GL_BLEND);
}

}  // namespace sosvr::gles
