#include "sosvr/gles/hidden_area_pass.hpp"

#include <cmath>

#include "sosvr/core/error.hpp"
#include "sosvr/gles/pass_state.hpp"

namespace sosvr::gles {

double hiddenAreaMarginPixels(const RenderSettings& settings) { return 8.0 + (settings.eyeScale < 1.0 ? 2.0 / settings.eyeScale : 0.0); }

HiddenArea::HiddenArea(std::span<const glm::vec2> triangles) {
  if (triangles.size() % 3 != 0) throw Error("a hidden area needs whole triangles: " + std::to_string(triangles.size()) + " vertices");
  for (const glm::vec2& v : triangles)
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw Error("a hidden area's vertex is not finite");
  vertexCount_ = static_cast<GLsizei>(triangles.size());
  if (empty()) return;
  vao_ = VertexArray();
  vao_.setLabel("hidden area");
  vertices_ = Buffer();
  vao_.bind();
  vertices_.setData(GL_ARRAY_BUFFER, std::as_bytes(triangles));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
  glBindVertexArray(0);
}

void HiddenAreaPass::draw(const RenderTarget& target, const Fov& fov, const HiddenArea& area) {
  const Bound& b = program_.get();
  b.program.use();
  b.tangents.set(glm::vec4(std::tan(fov.angleLeft), std::tan(fov.angleRight), std::tan(fov.angleUp), std::tan(fov.angleDown)));
  target.framebuffer.bind();
  glViewport(0, 0, target.width, target.height);
  area.vao_.bind();
  glDrawArrays(GL_TRIANGLES, 0, area.vertexCount_);
}

void HiddenAreaPass::markStencil(const EyeTargets& targets, const Fov& fov, const HiddenArea& area) {
  if (area.empty()) return;
  const ScopedPassState state(PassState::Stencil | PassState::ColorMask);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, static_cast<GLint>(kHiddenBit), 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glStencilMask(kHiddenBit);
  draw(targets.hypotheses, fov, area);
}

void HiddenAreaPass::fillMerge(const EyeTargets& targets, const Fov& fov, const HiddenArea& area) {
  if (!area.empty()) draw(targets.merge, fov, area);
}

}  // namespace sosvr::gles
