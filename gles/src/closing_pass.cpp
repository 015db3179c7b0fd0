#include "sosvr/gles/closing_pass.hpp"

#include "sosvr/gles/no_distance.hpp"
#include "sosvr/gles/pass_state.hpp"

namespace sosvr::gles {

ClosingPass::ClosingPass(const RenderSettings& expected) {
  const auto d = defines(expected, expected.binFactor());
  reduce_.get(d);
  if (masked(expected, expected.binFactor())) mask_.get(d);
}

std::vector<std::string> ClosingPass::defines(const RenderSettings& s, int bin) {
  std::vector<std::string> out = {"RADIUS " + std::to_string(s.closingRadius), "BIN " + std::to_string(bin)};
  if (s.splatTargets == SplatTargets::Packed) out.emplace_back("PACKED");
  if (masked(s, bin)) out.emplace_back("MASKED");
  return out;
}

void ClosingPass::use(const Bound& b, const EyeTargets& targets) {
  b.program.use();
  (targets.layout.splatTargets == SplatTargets::Packed ? targets.splat.texture : targets.splatDepth).bind(0);
  b.splat.set(0);
  b.offset.set(targets.layout.guard);
}

void ClosingPass::clear(EyeTargets& targets) const {
  targets.hypotheses.framebuffer.bind();
  const GLfloat empty[4] = {kNoDistance, kNoDistance, kNoDistance, kNoDistance};
  const GLint noClass = 0;
  glClearBufferfv(GL_COLOR, 0, empty);
  glClearBufferiv(GL_STENCIL, 0, &noClass);
}

StageWork ClosingPass::draw(EyeTargets& targets, const RenderSettings& s, int slot, FragmentCounter* counter, CountReduction* reduction) {
  const EyeLayout& layout = targets.layout;
  const bool packed = layout.splatTargets == SplatTargets::Packed;
  const bool mask = masked(s, layout.bin);
  const std::vector<std::string> d = defines(s, layout.bin);
  const std::uint64_t pixels = layout.eyePixels();
  const std::uint64_t splatTexel = bytesPerTexel(packed ? layout.distanceFormat() : layout.depthFormat());
  const std::uint64_t stencil = bytesPerTexel(GL_STENCIL_INDEX8);
  StageWork work;
  {  // the stencil and colour writes of the mask and the reduce
    const ScopedPassState state(PassState::Stencil | PassState::ColorMask);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    // The lens's hidden pixels (HiddenAreaPass's bit) are left alone throughout.
    const GLint reduceRef = mask ? static_cast<GLint>(closingMaskBit(slot)) | kFiniteClass : kFiniteClass;
    const GLuint reduceTest = mask ? closingMaskBit(slot) | kHiddenBit : kHiddenBit;
    if (mask) {
      // The slot's bit, raised where the shared texel holds a distance; the reduce is drawn where it is up.
      use(mask_.get(d), targets);
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glStencilFunc(GL_EQUAL, static_cast<GLint>(closingMaskBit(slot)), kHiddenBit);
      glStencilMask(closingMaskBit(slot));
      drawFullscreenInto(targets.hypotheses);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      work += drawWork(pixels, stencil, splatTexel + stencil);
  }
  use(reduce_.get(d), targets);
  if (slot >= 0) glColorMask(slot == 0, slot == 1, slot == 2, slot == 3);
  glStencilFunc(GL_EQUAL, reduceRef, reduceTest);
  glStencilMask(kFiniteClass);
  drawFullscreenInto(targets.hypotheses);
  }
  // The reduce shades the pixels whose mask bit is up (counted from the stencil, where asked); unmasked, every pixel.
  const std::uint64_t reduced =
      counter && reduction && mask ? counter->countStencil(targets.classes, layout.eyeWidth, layout.eyeHeight, static_cast<GLint>(closingMaskBit(slot)),
                                                           closingMaskBit(slot) | kHiddenBit, *reduction)
                                   : pixels;
  // Per shaded pixel: the (bin + 2r)² window of splat texels; out: the hypotheses' written channels and the stencil.
  const std::uint64_t span = static_cast<std::uint64_t>(layout.bin + 2 * s.closingRadius);
  const std::uint64_t hypotheses = bytesPerTexel(layout.distanceFormat());
  const std::uint64_t texelOut = (slot >= 0 ? hypotheses / 4 : hypotheses) + stencil;
  work += drawWork(reduced, texelOut, span * span * splatTexel + (mask ? stencil : 0));
  return work;
}

}  // namespace sosvr::gles
