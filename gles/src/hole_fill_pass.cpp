#include "sosvr/gles/hole_fill_pass.hpp"

namespace sosvr::gles {

HoleFillPass::HoleFillPass(const RenderSettings& expected) {
  if (expected.holeFill) {
    push_.get({"FIRST"});
    push_.get();
    pull_.get();
  }
  composite_.get();
}

StageWork HoleFillPass::draw(EyeTargets& targets, bool fill) {
  const std::uint64_t half = bytesPerTexel(GL_RGBA16F);
  const std::uint64_t bilinear = 4 * half;  // a GL_LINEAR read of a coarser level
  StageWork work;
  const size_t top = targets.pyramid.size() - 1;
  fill = fill && top > 0;
  if (fill) {
    const Push& first = push_.get({"FIRST"});
    first.program.use();
    targets.fillSource().texture.bind(0);
    targets.fillDistance().bind(1);
    first.color.set(0);
    first.distance.set(1);
    drawFullscreenInto(targets.pyramid[1]);
    work += drawWork(targets.pyramid[1].pixels(), half, 4 * (half + bytesPerTexel(GL_R32F)));
    const Push& push = push_.get();
    push.program.use();
    push.fine.set(0);
    for (size_t l = 2; l <= top; ++l) {
      targets.pyramid[l - 1].texture.bind(0);
      drawFullscreenInto(targets.pyramid[l]);
      work += drawWork(targets.pyramid[l].pixels(), half, 4 * half);
    }
    const Pull& pull = pull_.get();
    pull.program.use();
    pull.fine.set(0);
    pull.coarse.set(1);
    for (size_t l = top; l-- > 1;) {
      targets.pyramid[l].texture.bind(0);
      (l + 1 == top ? targets.pyramid[top] : targets.pulled[l + 1]).texture.bind(1);
      drawFullscreenInto(targets.pulled[l]);
      work += drawWork(targets.pulled[l].pixels(), half, half + bilinear);
    }
  }
  const bool upsampled = targets.layout.upsampled();
  std::vector<std::string> defines;
  if (!upsampled && targets.bottomUp) defines.emplace_back("BOTTOM_UP");
  if (targets.markHoles) defines.emplace_back("MARK_HOLES");
  const Composite& composite = composite_.get(defines);
  composite.program.use();
  targets.fillSource().texture.bind(0);
  if (fill) (top == 1 ? targets.pyramid[1] : targets.pulled[1]).texture.bind(1);
  composite.color.set(0);
  composite.coarse.set(1);
  composite.fill.set(fill ? 1 : 0);
  const RenderTarget& out = upsampled ? targets.composite : targets.finalOutput();
  drawFullscreenInto(out);
  work += drawWork(out.pixels(), bytesPerTexel(upsampled ? GL_RGBA16F : GL_SRGB8_ALPHA8), half + (fill ? bilinear : 0));
  return work;
}

}  // namespace sosvr::gles
