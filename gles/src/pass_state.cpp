#include "sosvr/gles/pass_state.hpp"

#include "sosvr/gles/gl.hpp"

namespace sosvr::gles {

ScopedPassState::~ScopedPassState() {
  if (has(changes_, PassState::Stencil)) {
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0xFF);
  }
  if (has(changes_, PassState::Depth)) {
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
  }
  if (has(changes_, PassState::ColorMask)) glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (has(changes_, PassState::Blend)) {
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
  }
}

namespace {

GLint integer(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

}  // namespace

std::string restingStateDifference() {
  std::string differs;
  auto check = [&](bool rests, const char* what) {
    if (!rests) differs += (differs.empty() ? "" : ", ") + std::string(what);
  };
  check(!glIsEnabled(GL_STENCIL_TEST), "GL_STENCIL_TEST enabled");
  check(integer(GL_STENCIL_FUNC) == GL_ALWAYS, "stencil function not GL_ALWAYS");
  check(integer(GL_STENCIL_FAIL) == GL_KEEP && integer(GL_STENCIL_PASS_DEPTH_FAIL) == GL_KEEP && integer(GL_STENCIL_PASS_DEPTH_PASS) == GL_KEEP,
        "stencil operations not GL_KEEP");
  check((integer(GL_STENCIL_WRITEMASK) & 0xFF) == 0xFF, "stencil write mask not 0xFF");
  check(!glIsEnabled(GL_DEPTH_TEST), "GL_DEPTH_TEST enabled");
  check(integer(GL_DEPTH_FUNC) == GL_LESS, "depth function not GL_LESS");
  GLboolean depthMask = GL_FALSE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
  check(depthMask == GL_TRUE, "depth writes off");
  GLboolean colorMask[4] = {};
  glGetBooleanv(GL_COLOR_WRITEMASK, colorMask);
  check(colorMask[0] && colorMask[1] && colorMask[2] && colorMask[3], "a colour channel masked");
  check(!glIsEnabled(GL_BLEND), "GL_BLEND enabled");
  check(integer(GL_BLEND_SRC_RGB) == GL_ONE && integer(GL_BLEND_DST_RGB) == GL_ZERO && integer(GL_BLEND_EQUATION_RGB) == GL_FUNC_ADD,
        "blending not GL_ONE, GL_ZERO, GL_FUNC_ADD");
  return differs;
}

}  // namespace sosvr::gles
