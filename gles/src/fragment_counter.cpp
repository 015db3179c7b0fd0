#include "sosvr/gles/fragment_counter.hpp"

#include "sosvr/gles/extensions.hpp"
#include "sosvr/gles/pass_state.hpp"

namespace sosvr::gles {

bool FragmentCounter::supported() { return hasGlExtension("GL_EXT_color_buffer_float") && hasGlExtension("GL_EXT_float_blend"); }

void FragmentCounter::begin(int width, int height) {
  if (target_.width != width || target_.height != height) target_ = makeRenderTarget(GL_R32F, width, height, "fragment count");
  target_.framebuffer.bind();
  glViewport(0, 0, width, height);
  const GLfloat zero[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, zero);
  blending_.emplace(PassState::Blend);  // until end()
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendEquation(GL_FUNC_ADD);
}

std::uint64_t FragmentCounter::end(CountReduction& reduction) {
  blending_.reset();
  return static_cast<std::uint64_t>(reduction.count(target_.texture, CountReduction::Source::Values));
}

std::uint64_t FragmentCounter::countStencil(const Renderbuffer& stencil, int width, int height, GLint ref, GLuint mask,
                                            CountReduction& reduction) {
  if (stencilTarget_.width != width || stencilTarget_.height != height)
    stencilTarget_ = makeRenderTarget(GL_R32F, width, height, "stencil count");
  stencilTarget_.framebuffer.attach(GL_STENCIL_ATTACHMENT, stencil).requireComplete("stencil count");
  const GLfloat zero[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, zero);
  fullscreen_.get().program.use();
  {
    const ScopedPassState state(PassState::Stencil);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, ref, mask);
    glStencilMask(0x00);
    drawFullscreenInto(stencilTarget_);
  }
  // Detached again (a Renderbuffer without a name is 0), so that a stencil the eye's targets free is freed.
  stencilTarget_.framebuffer.attach(GL_STENCIL_ATTACHMENT, Renderbuffer(NoCreate));
  return static_cast<std::uint64_t>(reduction.count(stencilTarget_.texture, CountReduction::Source::Values));
}

}  // namespace sosvr::gles
