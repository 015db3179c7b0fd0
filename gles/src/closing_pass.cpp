#include "sosvr/gles/closing_pass.hpp"

#include "sosvr/gles/hidden_area_pass.hpp"
#include "sosvr/gles/no_distance.hpp"

namespace sosvr::gles {

ClosingPass::ClosingPass(const RenderSettings& expected) {
  variants_.get(defines(expected.closingRadius, expected.binFactor(), expected.splatTargets));
}

std::vector<std::string> ClosingPass::defines(int closingRadius, int bin, SplatTargets targets) {
  std::vector<std::string> out = {"RADIUS " + std::to_string(closingRadius), "BIN " + std::to_string(bin)};
  if (targets == SplatTargets::Packed) out.emplace_back("PACKED");
  return out;
}

void ClosingPass::clear(EyeTargets& targets) const {
  targets.hypotheses.framebuffer.bind();
  const GLfloat empty[4] = {kNoDistance, kNoDistance, kNoDistance, kNoDistance};
  const GLint noClass = 0;
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilMask(0xFF);
  glClearBufferfv(GL_COLOR, 0, empty);
  glClearBufferiv(GL_STENCIL, 0, &noClass);
}

StageWork ClosingPass::draw(EyeTargets& targets, int closingRadius, int slot) {
  const EyeLayout& layout = targets.layout;
  const bool packed = layout.splatTargets == SplatTargets::Packed;
  const Bound& b = variants_.get(defines(closingRadius, layout.bin, layout.splatTargets));
  b.program.use();
  (packed ? targets.splat.texture : targets.splatDepth).bind(0);
  b.splat.set(0);
  b.offset.set(layout.guard);
  if (slot >= 0) glColorMask(slot == 0, slot == 1, slot == 2, slot == 3);
  glEnable(GL_STENCIL_TEST);
  // Pixels the lens never shows (HiddenAreaPass's bit) are skipped; the others get their class in the low bits.
  glStencilFunc(GL_EQUAL, kFiniteClass, kHiddenBit);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glStencilMask(0xFF & ~kHiddenBit);
  drawFullscreenInto(targets.hypotheses);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // Per eye pixel: the (bin + 2r)² window of splat texels; out: the hypotheses' written channels and the stencil (at
  // most: an empty pixel is discarded).
  const std::uint64_t span = static_cast<std::uint64_t>(layout.bin + 2 * closingRadius);
  const std::uint64_t hypotheses = bytesPerTexel(layout.distanceFormat());
  const std::uint64_t texelIn = packed ? hypotheses : bytesPerTexel(layout.depthFormat());
  const std::uint64_t texelOut = (slot >= 0 ? hypotheses / 4 : hypotheses) + bytesPerTexel(GL_STENCIL_INDEX8);
  return drawWork(layout.eyePixels(), texelOut, span * span * texelIn);
}

}  // namespace sosvr::gles
