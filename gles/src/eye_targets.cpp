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
  }
  const int fw = next.fillWidth(), fh = next.fillHeight();
  if (!next.supersampled()) {
    reduced = RenderTarget{};
    reducedDistance = Texture2D(NoCreate);
  } else if (reduced.width != fw || reduced.height != fh) {
    reduced = makeRenderTarget(GL_RGBA16F, fw, fh, "reduced colour");
    reducedDistance = Texture2D();
    reducedDistance.allocate(GL_R32F, fw, fh).setFilter(GL_NEAREST, GL_NEAREST).setLabel("reduced distance");
    reduced.framebuffer.attach(GL_COLOR_ATTACHMENT1, reducedDistance).setDrawBuffers({GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1});
    reduced.framebuffer.requireComplete("reduced target");
  }
  if (!allocated_ || layout.fillWidth() != fw || layout.fillHeight() != fh) {  // `layout` is still the previous one
    pyramid.clear();
    pulled.clear();
    pyramid.emplace_back();  // level 0: the fill's source itself
    pulled.emplace_back();
    for (int lw = fw, lh = fh; lw > 1 || lh > 1;) {
      lw = (lw + 1) / 2, lh = (lh + 1) / 2;
      pyramid.push_back(makeRenderTarget(GL_RGBA16F, lw, lh, "push level", GL_LINEAR));
      // The top level is its own pull; level 0's pull is folded into the composite.
      pulled.push_back(lw > 1 || lh > 1 ? makeRenderTarget(GL_RGBA16F, lw, lh, "pull level", GL_LINEAR) : RenderTarget{});
    }
  }
  if (!next.upsampled()) composite = RenderTarget{};
  else if (composite.width != w || composite.height != h)
    composite = makeRenderTarget(GL_RGBA16F, w, h, "composite", GL_LINEAR);  // bilinear: the resolve resamples it
  if (destination) output = RenderTarget{};
  else if (output.width != next.outputWidth || output.height != next.outputHeight)
    output = makeRenderTarget(GL_SRGB8_ALPHA8, next.outputWidth, next.outputHeight, "eye output");
  layout = next;
  allocated_ = true;
}

std::size_t EyeTargets::bytes() const {
  std::size_t total = splat.bytes() + hypotheses.bytes() + merge.bytes() + reduced.bytes() + composite.bytes() + output.bytes();
  if (splatDepth) total += static_cast<std::size_t>(splatDepth.width()) * splatDepth.height() * bytesPerTexel(splatDepth.internalFormat());
  if (classes) total += static_cast<std::size_t>(merge.width) * merge.height * bytesPerTexel(GL_STENCIL_INDEX8);
  for (const Texture2D* t : {&mergeDistance, &reducedDistance})
    if (*t) total += static_cast<std::size_t>(t->width()) * t->height() * bytesPerTexel(GL_R32F);
  for (const auto& t : pyramid) total += t.bytes();
  for (const auto& t : pulled) total += t.bytes();
  return total;
}

}  // namespace sosvr::gles
