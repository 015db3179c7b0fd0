#include "sosvr/gles/hole_fill_pass.hpp"

#include "sosvr/core/render/hole_fill.hpp"

namespace sosvr::gles {

namespace {

// The variant of every hole-fill program for a fill source, with or without the first push's inputs.
std::vector<std::string> sourceDefines(HoleFillFrom from, std::vector<std::string> defines = {}) {
  if (from == HoleFillFrom::Background) defines.emplace_back("BACKGROUND");
  return defines;
}

}  // namespace

HoleFillPass::HoleFillPass(const RenderSettings& expected) {
  if (expected.holeFill) {
    push_.get(sourceDefines(expected.holeFillFrom, {"FIRST"}));
    push_.get(sourceDefines(expected.holeFillFrom));
    pull_.get(sourceDefines(expected.holeFillFrom));
  }
  composite_.get(sourceDefines(expected.holeFill ? expected.holeFillFrom : HoleFillFrom::All));
}

StageWork HoleFillPass::draw(EyeTargets& targets, bool fill, HoleFillFrom from) {
  const auto tolerance = static_cast<float>(kHoleFillLayerTolerance);
  const std::uint64_t half = bytesPerTexel(GL_RGBA16F);
  const std::uint64_t bilinear = 4 * half;  // a GL_LINEAR read of a coarser level
  StageWork work;
  const size_t top = targets.pyramid.size() - 1;
  fill = fill && top > 0;
  if (fill) {
    const Push& first = push_.get(sourceDefines(from, {"FIRST"}));
    first.program.use();
    first.layerTolerance.set(tolerance);
    targets.fillSource().texture.bind(0);
    targets.fillDistance().bind(1);
    first.color.set(0);
    first.distance.set(1);
    drawFullscreenInto(targets.pyramid[1]);
    work += drawWork(targets.pyramid[1].pixels(), half, 4 * (half + bytesPerTexel(GL_R32F)));
    const Push& push = push_.get(sourceDefines(from));
    push.program.use();
    push.fine.set(0);
    push.layerTolerance.set(tolerance);
    for (size_t l = 2; l <= top; ++l) {
      targets.pyramid[l - 1].texture.bind(0);
      drawFullscreenInto(targets.pyramid[l]);
      work += drawWork(targets.pyramid[l].pixels(), half, 4 * half);
    }
    const Pull& pull = pull_.get(sourceDefines(from));
    pull.program.use();
    pull.fine.set(0);
    pull.coarse.set(1);
    pull.layerTolerance.set(tolerance);
    for (size_t l = top; l-- > 1;) {
      targets.pyramid[l].texture.bind(0);
      (l + 1 == top ? targets.pyramid[top] : targets.pulled[l + 1]).texture.bind(1);
      drawFullscreenInto(targets.pulled[l]);
      work += drawWork(targets.pulled[l].pixels(), half, half + bilinear);
    }
  }
  const bool upsampled = targets.layout.upsampled();
  std::vector<std::string> defines = sourceDefines(fill ? from : HoleFillFrom::All);
  if (!upsampled && targets.bottomUp) defines.emplace_back("BOTTOM_UP");
  if (targets.markHoles) defines.emplace_back("MARK_HOLES");
  const Composite& composite = composite_.get(defines);
  composite.program.use();
  targets.fillSource().texture.bind(0);
  if (fill) (top == 1 ? targets.pyramid[1] : targets.pulled[1]).texture.bind(1);
  composite.color.set(0);
  composite.coarse.set(1);
  composite.fill.set(fill ? 1 : 0);
  composite.layerTolerance.set(tolerance);
  const RenderTarget& out = upsampled ? targets.composite : targets.finalOutput();
  drawFullscreenInto(out);
  work += drawWork(out.pixels(), bytesPerTexel(upsampled ? GL_RGBA16F : GL_SRGB8_ALPHA8), half + (fill ? bilinear : 0));
  return work;
}

}  // namespace sosvr::gles
