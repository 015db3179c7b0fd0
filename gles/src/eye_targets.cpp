#include "sosvr/gles/eye_targets.hpp"

namespace sosvr::gles {

void EyeTargets::ensure(const EyeLayout& next) {
  const bool packed = next.splatTargets == SplatTargets::Packed;
  const int binnedWidth = next.binnedWidth(), binnedHeight = next.binnedHeight();
  const bool precisionChanged = allocated_ && next.precision != layout.precision;
  if (!allocated_ || precisionChanged || splat.width != binnedWidth || splat.height != binnedHeight ||
      packed != static_cast<bool>(splat.texture)) {
    splat = RenderTarget{};
    splatDepth = Texture2D();
    splatDepth.allocate(next.depthFormat(), binnedWidth, binnedHeight).setFilter(GL_NEAREST, GL_NEAREST).setLabel("splat depth");
    if (packed) {
      splat = makeRenderTarget(next.distanceFormat(), binnedWidth, binnedHeight, "splat distances");
      splat.framebuffer.attach(GL_DEPTH_ATTACHMENT, splatDepth).requireComplete("splat target");
    } else {
      splat.framebuffer = Framebuffer();
      splat.framebuffer.attach(GL_DEPTH_ATTACHMENT, splatDepth).setDrawBuffers({GL_NONE}).setLabel("splat target");
      splat.framebuffer.requireComplete("splat target");
    }
    splat.width = binnedWidth;
    splat.height = binnedHeight;
  }
  const int w = next.eyeWidth, h = next.eyeHeight;
  if (!allocated_ || precisionChanged || merge.width != w || merge.height != h) {
    classes = Renderbuffer();
    classes.allocate(GL_STENCIL_INDEX8, w, h).setLabel("pixel classes");
    hypotheses = makeRenderTarget(next.distanceFormat(), w, h, "hypotheses");
    hypotheses.framebuffer.attach(GL_STENCIL_ATTACHMENT, classes).requireComplete("hypotheses target");
    merge = makeRenderTarget(GL_RGBA16F, w, h, "merge colour");
    mergeDistance = Texture2D();
    mergeDistance.allocate(GL_R32F, w, h).setFilter(GL_NEAREST, GL_NEAREST).setLabel("merge distance");
    merge.framebuffer.attach(GL_COLOR_ATTACHMENT1, mergeDistance).setDrawBuffers({GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1});
    merge.framebuffer.attach(GL_STENCIL_ATTACHMENT, classes).requireComplete("merge target");
    pyramid.clear();
    pulled.clear();
    pyramid.emplace_back();  // level 0: the merge target itself
    pulled.emplace_back();
    for (int lw = w, lh = h; lw > 1 || lh > 1;) {
      lw = (lw + 1) / 2, lh = (lh + 1) / 2;
      pyramid.push_back(makeRenderTarget(GL_RGBA16F, lw, lh, "push level", GL_LINEAR));
      // The top level is its own pull; level 0's pull is folded into the composite.
      pulled.push_back(lw > 1 || lh > 1 ? makeRenderTarget(GL_RGBA16F, lw, lh, "pull level", GL_LINEAR) : RenderTarget{});
    }
  }
  if (!next.scaled()) composite = RenderTarget{};
  else if (composite.width != w || composite.height != h)
    composite = makeRenderTarget(GL_RGBA16F, w, h, "composite", GL_LINEAR);  // bilinear: the resolve resamples it
  if (destination) output = RenderTarget{};
  else if (output.width != next.outputWidth || output.height != next.outputHeight)
    output = makeRenderTarget(GL_SRGB8_ALPHA8, next.outputWidth, next.outputHeight, "eye output");
  layout = next;
  allocated_ = true;
}

std::size_t EyeTargets::bytes() const {
  std::size_t total = splat.bytes() + hypotheses.bytes() + merge.bytes() + composite.bytes() + output.bytes();
  if (splatDepth) total += static_cast<std::size_t>(splatDepth.width()) * splatDepth.height() * bytesPerTexel(splatDepth.internalFormat());
  if (classes) total += static_cast<std::size_t>(merge.width) * merge.height * bytesPerTexel(GL_STENCIL_INDEX8);
  if (mergeDistance) total += static_cast<std::size_t>(mergeDistance.width()) * mergeDistance.height() * bytesPerTexel(GL_R32F);
  for (const auto& t : pyramid) total += t.bytes();
  for (const auto& t : pulled) total += t.bytes();
  return total;
}

}  // namespace sosvr::gles
