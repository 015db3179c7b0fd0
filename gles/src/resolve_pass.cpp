#include "sosvr/gles/resolve_pass.hpp"

#include "sosvr/core/render/supersampling.hpp"

namespace sosvr::gles {
namespace {

std::vector<std::string> rowOrderDefines(bool bottomUp) {
  return bottomUp ? std::vector<std::string>{"BOTTOM_UP"} : std::vector<std::string>{};
}

std::vector<std::string> reduceDefines(int factor) { return {"FACTOR " + std::to_string(factor)}; }

}  // namespace

ResolvePass::ResolvePass(const RenderSettings& expected) {
  if (expected.eyeScale < 1.0) upsample_.get();
  if (expected.eyeScale > 1.0) reduce_.get(reduceDefines(supersamplingFactor(expected)));
}

StageWork ResolvePass::draw(EyeTargets& targets) {
  const std::size_t colorRead = 4 * bytesPerTexel(GL_RGBA16F);
  if (targets.layout.upsampled()) {
    const Upsample& b = upsample_.get(rowOrderDefines(targets.bottomUp));
    b.program.use();
    targets.composite.texture.bind(0);
    b.image.set(0);
    drawFullscreenInto(targets.finalOutput());
    return drawWork(targets.finalOutput().pixels(), bytesPerTexel(GL_SRGB8_ALPHA8), colorRead);
  }
  const int factor = targets.layout.eyeWidth / targets.layout.outputWidth;
  const Reduce& b = reduce_.get(reduceDefines(factor));
  b.program.use();
  targets.merge.texture.bind(0);
  targets.mergeDistance.bind(1);
  b.image.set(0);
  b.distance.set(1);
  b.step.set(static_cast<float>(kSilhouetteStep));
  drawFullscreenInto(targets.reduced);
  // Per output pixel: its factor² distances and colours, and at an even factor the 4x4 of the centre's Catmull-Rom.
  const std::size_t covered = static_cast<std::size_t>(factor) * factor;
  const std::size_t colours = covered + (factor % 2 == 0 ? 16 : 0);
  return drawWork(targets.reduced.pixels(), bytesPerTexel(GL_RGBA16F) + bytesPerTexel(GL_R32F),
                  covered * bytesPerTexel(GL_R32F) + colours * bytesPerTexel(GL_RGBA16F));
}

}  // namespace sosvr::gles
