#include "sosvr/gles/sos_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sosvr/core/data/interruption.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/render_geometry.hpp"
#include "sosvr/core/render/reference_renderer.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/no_distance.hpp"
#include "sosvr/gles/readback.hpp"

namespace sosvr::gles {

namespace {

const RenderSettings& validated(const RenderSettings& s) {
  s.validate();
  return s;
}

}  // namespace

SosRenderer::SosRenderer(const GpuSosDataset& dataset, const RenderSettings& expected)
    : dataset_(dataset),
      splat_(dataset, validated(expected)),
      closing_(expected),
      merge_(dataset, expected),
      holeFill_(expected),
      resolve_(expected),
      timer_(std::make_unique<StageTimer>()) {
  GLfloat pointRange[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, pointRange);
  largestPoint_ = static_cast<int>(pointRange[1]);
}

void SosRenderer::setCountWork(bool on) {
  if (on && !FragmentCounter::supported())
    throw Error("counting work needs float colour targets with blending (GL_EXT_color_buffer_float, GL_EXT_float_blend)");
  fragmentCounter_ = on ? std::make_unique<FragmentCounter>() : nullptr;
}

EyeLayout SosRenderer::layoutFor(const EyeCamera& outputEye, const EyeCamera& eye, const RenderSettings& s) const {
  EyeLayout layout;
  layout.eyeWidth = eye.width;
  layout.eyeHeight = eye.height;
  layout.bin = s.binFactor();
  layout.guard = splatGuardPixels(s.maxPointSize, s.closingRadius);
  layout.outputWidth = outputEye.width;
  layout.outputHeight = outputEye.height;
  layout.splatTargets = s.splatTargets;
  layout.precision = s.targetPrecision;
  GLint maxViewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  const int need = std::max({layout.binnedWidth(), layout.binnedHeight(), outputEye.width, outputEye.height});
  if (outputEye.width < 1 || outputEye.height < 1 || layout.binnedWidth() > maxViewport[0] || layout.binnedHeight() > maxViewport[1] ||
      outputEye.width > maxViewport[0] || outputEye.height > maxViewport[1])
    throw Error("eye size " + std::to_string(outputEye.width) + "x" + std::to_string(outputEye.height) + " needs a " +
                std::to_string(need) + " pixel target, beyond GL_MAX_VIEWPORT_DIMS " + std::to_string(maxViewport[0]) + "x" +
                std::to_string(maxViewport[1]));
  // The closing's min filter grows every point by the closing radius on each side.
  if (s.maxPointSize + 2 * s.closingRadius > largestPoint_)
    throw Error("max point size " + std::to_string(s.maxPointSize) + " plus twice the closing radius " + std::to_string(s.closingRadius) +
                " exceeds this driver's largest point, " + std::to_string(largestPoint_) + " pixels");
  return layout;
}

EyeStats SosRenderer::renderEye(const EyeCamera& eye, const RenderSettings& settings) {
  return render(eye, settings, nullptr, RowOrder::TopDown);
}

EyeStats SosRenderer::renderEye(const EyeCamera& eye, const RenderSettings& settings, const RenderTarget& destination, RowOrder order) {
  if (destination.width != eye.width || destination.height != eye.height)
    throw Error("the destination is " + std::to_string(destination.width) + "x" + std::to_string(destination.height) + ", the eye " +
                std::to_string(eye.width) + "x" + std::to_string(eye.height));
  return render(eye, settings, &destination, order);
}

EyeStats SosRenderer::render(const EyeCamera& outputEye, const RenderSettings& s, const RenderTarget* destination, RowOrder order) {
  throwIfInterrupted();  // a frame is the unit of work a signal stops at
  s.validate();
  outputEye.fov.validate();
  const SosParams& params = dataset_.params();
  const EyeCamera eye = scaledEye(outputEye, s.eyeScale);
  targets_.destination = destination;
  targets_.ensure(layoutFor(outputEye, eye, s));
  targets_.bottomUp = order == RowOrder::BottomUp;
  const double farDistance = farFieldDistance(params, eye);
  const std::vector<int> chosen = selectHypotheses(params, eye.pose, s.hypotheses);
  FragmentCounter* counter = fragmentCounter_.get();
  CountReduction* counting = counter ? &counts_ : nullptr;
  EyeStats stats;
  auto record = [&](Stage stage, const StageWork& work) {
    if (counter) stats.work[stage] += work;
  };
  vao_.bind();
  glDisable(GL_BLEND);

  const auto frameStart = std::chrono::steady_clock::now();
  closing_.clear(targets_);
  if (hiddenArea_) {
    hiddenAreaPass_.markStencil(targets_, eye.fov, *hiddenArea_);
    vao_.bind();  // the full-screen draws' (attribute-less) vertex array again
  }
  // Packed: every hypothesis into its channel of one target (the depth buffer cleared for each, so each channel keeps
  // its own nearest), closed once. Sequential: one hypothesis at a time through the depth buffer, each closed into its
  // channel of the hypotheses.
  const bool packed = s.splatTargets == SplatTargets::Packed;
  for (size_t slot = 0; slot < chosen.size(); ++slot) {
    timer_->begin(stageName(Stage::Splat));
    const SplatPass::Result splat = splat_.draw(targets_, eye, chosen[slot], static_cast<int>(slot), s, farDistance, counter, counting);
    timer_->end();
    record(Stage::Splat, splat.work);
    for (const TileSelection* tiles : {&splat.tiles, &splat.edgeTiles}) {
      stats.tilesDrawn += tiles->drawnTiles;
      stats.tilesCulled += tiles->culledByFrustum;
      stats.tilesFarField += tiles->skippedFarField;
    }
    if (!packed) {
      timer_->begin(stageName(Stage::Closing));
      record(Stage::Closing, closing_.draw(targets_, s, static_cast<int>(slot), counter, counting));
      timer_->end();
    }
  }
  if (packed) {
    timer_->begin(stageName(Stage::Closing));
    record(Stage::Closing, closing_.draw(targets_, s, -1, counter, counting));
    timer_->end();
  }

  timer_->begin(stageName(Stage::Merge));
  record(Stage::Merge, merge_.draw(targets_, eye, s, chosen, farDistance, counter, counting));
  if (hiddenArea_) {
    hiddenAreaPass_.fillMerge(targets_, eye.fov, *hiddenArea_);
    vao_.bind();
  }
  timer_->end();

  // A supersampled eye is reduced before its holes are filled (at the output size, as an unscaled eye's); an upsampled
  // one is filled first and upsampled last.
  auto resolve = [&] {
    timer_->begin(stageName(Stage::Resolve));
    record(Stage::Resolve, resolve_.draw(targets_));
    timer_->end();
  };
  if (targets_.layout.supersampled()) resolve();
  timer_->begin(stageName(Stage::HoleFill));
  record(Stage::HoleFill, holeFill_.draw(targets_, s.holeFill, s.holeFillFrom));
  timer_->end();
  if (targets_.layout.upsampled()) resolve();

  const std::map<std::string, double> times = timer_->collect();
  for (const Stage stage : kStages)
    if (const auto it = times.find(stageName(stage)); it != times.end()) stats.stageMs[stage] = it->second;
  stats.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count();
  // A timer query can come back absurd (seen on llvmpipe for the very first one); the frame's wall time bounds it.
  if (stats.frameMs() > 1.5 * stats.wallMs + 1.0) {
    stats.stageMs.clear();
    stats.stagesAttributed = false;
  }
  stats.holeFraction = counts_.count(targets_.merge.texture, CountReduction::Source::Holes) / static_cast<double>(targets_.layout.eyePixels());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  SOSVR_GL_CHECK("SosRenderer::renderEye");
  return stats;
}

ColorImage SosRenderer::readColor() const {
  const RenderTarget& output = targets_.finalOutput();
  return readSrgb8Color(&output.framebuffer, output.width, output.height, targets_.bottomUp ? RowOrder::BottomUp : RowOrder::TopDown);
}

DepthImage SosRenderer::readDistance() const {
  const int w = targets_.merge.width, h = targets_.merge.height;
  std::vector<float> rgba(static_cast<size_t>(w) * h * 4);
  targets_.merge.framebuffer.bind();
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  DepthImage out(w, h);
  for (size_t i = 0; i < out.values.size(); ++i) out.values[i] = rgba[i * 4] >= kFiniteLimit ? INFINITY : rgba[i * 4];
  return out;
}

std::vector<std::uint8_t> SosRenderer::readHoles() const {
  const int w = targets_.merge.width, h = targets_.merge.height;
  std::vector<float> rgba(static_cast<size_t>(w) * h * 4);
  targets_.merge.framebuffer.bind();
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  std::vector<std::uint8_t> out(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < out.size(); ++i) out[i] = rgba[i * 4 + 3] < 0.25f ? 1 : 0;  // coverage.glsl's isHole
  return out;
}

std::size_t SosRenderer::targetMemoryBytes() const { return targets_.bytes() + counts_.bytes(); }

}  // namespace sosvr::gles
