#include "sosvr/gles/resolve_pass.hpp"

namespace sosvr::gles {

ResolvePass::ResolvePass(const RenderSettings& expected) {
  if (expected.eyeScale < 1.0) resolve_.get();
}

StageWork ResolvePass::draw(EyeTargets& targets) {
  const Bound& b = resolve_.get(targets.bottomUp ? std::vector<std::string>{"BOTTOM_UP"} : std::vector<std::string>{});
  b.program.use();
  targets.composite.texture.bind(0);
  b.image.set(0);
  drawFullscreenInto(targets.finalOutput());
  return drawWork(targets.finalOutput().pixels(), bytesPerTexel(GL_SRGB8_ALPHA8), 4 * bytesPerTexel(GL_RGBA16F));
}

}  // namespace sosvr::gles
