#include "sosvr/gles/sos_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/error.hpp"
#include "sosvr/core/reference_renderer.hpp"
#include "sosvr/core/render_geometry.hpp"
#include "sosvr/core/srgb.hpp"
#include "sosvr/gles/gl_error.hpp"
#include "sosvr/gles/readback.hpp"
#include "sosvr/gles/sos_uniforms.hpp"
#include "sosvr/gles/tile_culling.hpp"

namespace sosvr::gles {

namespace {

constexpr float kEmptyDistance = 3.0e38f;

std::size_t bytesPerPixel(GLenum format) {
  switch (format) {
    case GL_R32F: return 4;
    case GL_RGBA16F: return 8;
    case GL_RGBA32F: return 16;
    case GL_SRGB8_ALPHA8: return 4;
    default: return 4;
  }
}

glm::vec4 tangents(const Fov& fov) {
  return {static_cast<float>(std::tan(fov.angleLeft)), static_cast<float>(std::tan(fov.angleRight)),
          static_cast<float>(std::tan(fov.angleUp)), static_cast<float>(std::tan(fov.angleDown))};
}

}  // namespace

std::vector<std::string> SosRenderer::mergeDefines(const RenderSettings& s) const {
  std::vector<std::string> defines = depthDefines_;
  defines.push_back("HYPOTHESES " + std::to_string(s.hypotheses));
  defines.push_back("REFINE " + std::to_string(s.refineIterations));
  defines.push_back(std::string("FILTER ") + (s.filter == LookupFilter::Nearest    ? "kFilterNearest"
                                              : s.filter == LookupFilter::Bilinear ? "kFilterBilinear"
                                                                                   : "kFilterBicubic"));
  return defines;
}

RenderTarget makeRenderTarget(GLenum format, int width, int height, const char* label, GLenum filter) {
  RenderTarget t;
  t.texture = Texture2D();
  t.texture.allocate(format, width, height).setFilter(filter, filter).setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE).setLabel(label);
  t.framebuffer = Framebuffer();
  t.framebuffer.attach(GL_COLOR_ATTACHMENT0, t.texture).setLabel(label);
  t.framebuffer.requireComplete(label);
  t.width = width;
  t.height = height;
  return t;
}

double EyeStats::totalMs() const {
  double total = 0.0;
  for (const auto& [stage, ms] : stageMs) total += ms;
  return total;
}

SosRenderer::SosRenderer(const GpuSosDataset& dataset) : dataset_(dataset) {
  if (dataset.depthFormat() == GpuDepthFormat::InverseU16) depthDefines_.emplace_back("DEPTH_U16");
  splat_ = buildProgram("splat.vert", "splat.frag", depthDefines_);
  reduce_ = buildProgram("fullscreen.vert", "reduce_min.frag");
  // The default variants now, so that a broken driver fails at construction rather than mid-frame.
  programs_.get("fullscreen.vert", "lookup_merge.frag", mergeDefines(RenderSettings{}));
  premultiply_ = buildProgram("fullscreen.vert", "hole_premultiply.frag");
  push_ = buildProgram("fullscreen.vert", "hole_push.frag");
  pull_ = buildProgram("fullscreen.vert", "hole_pull.frag");
  composite_ = buildProgram("fullscreen.vert", "composite.frag");
  resolve_ = buildProgram("fullscreen.vert", "resolve.frag");
  count_ = buildProgram("fullscreen.vert", "hole_count.frag");
  vao_ = VertexArray();
  timer_ = std::make_unique<StageTimer>();
}

void SosRenderer::ensureTargets(int eyeWidth, int eyeHeight, int binnedWidth, int binnedHeight, int outputWidth,
                                int outputHeight) {
  if (splatA_.width != binnedWidth || splatA_.height != binnedHeight) {
    splatA_ = makeRenderTarget(GL_RGBA32F, binnedWidth, binnedHeight, "splat A");
    splatB_ = makeRenderTarget(GL_RGBA32F, binnedWidth, binnedHeight, "splat B");
    splatDepth_ = Renderbuffer();
    splatDepth_.allocate(GL_DEPTH_COMPONENT24, binnedWidth, binnedHeight).setLabel("splat depth");
    splatA_.framebuffer.attach(GL_DEPTH_ATTACHMENT, splatDepth_);
    splatA_.framebuffer.requireComplete("splat target");
  }
  if (mergeColor_.width != eyeWidth || mergeColor_.height != eyeHeight || !hypotheses_.texture) {
    hypotheses_ = makeRenderTarget(GL_RGBA32F, eyeWidth, eyeHeight, "hypotheses");
    mergeColor_ = makeRenderTarget(GL_RGBA16F, eyeWidth, eyeHeight, "merge colour");
    mergeDistance_ = Texture2D();
    mergeDistance_.allocate(GL_R32F, eyeWidth, eyeHeight).setFilter(GL_NEAREST, GL_NEAREST).setLabel("merge distance");
    mergeColor_.framebuffer.attach(GL_COLOR_ATTACHMENT1, mergeDistance_).setDrawBuffers({GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1});
    mergeColor_.framebuffer.requireComplete("merge target");
    pyramid_.clear();
    pulled_.clear();
    for (int w = eyeWidth, h = eyeHeight;; w = (w + 1) / 2, h = (h + 1) / 2) {
      pyramid_.push_back(makeRenderTarget(GL_RGBA16F, w, h, "push level", GL_LINEAR));
      pulled_.push_back(makeRenderTarget(GL_RGBA16F, w, h, "pull level", GL_LINEAR));
      if (w == 1 && h == 1) break;
    }
    counts_.clear();
    for (int w = eyeWidth, h = eyeHeight; w > 1 || h > 1;) {
      w = (w + 3) / 4, h = (h + 3) / 4;
      counts_.push_back(makeRenderTarget(GL_R32F, w, h, "hole count"));
    }
    // Bilinear: the output resamples it when eye scale < 1.
    compositeTarget_ = makeRenderTarget(GL_RGBA16F, eyeWidth, eyeHeight, "composite", GL_LINEAR);
  }
  if (output_.width != outputWidth || output_.height != outputHeight)
    output_ = makeRenderTarget(GL_SRGB8_ALPHA8, outputWidth, outputHeight, "eye output");
}

void SosRenderer::drawFullscreen(const RenderTarget& target) const {
  target.framebuffer.bind();
  glViewport(0, 0, target.width, target.height);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

EyeStats SosRenderer::renderEye(const EyeCamera& outputEye, const RenderSettings& s) {
  s.validate();
  outputEye.fov.validate();
  const SosParams& params = dataset_.params();
  const EyeCamera eye = scaledEye(outputEye, s.eyeScale);
  const int bin = s.binFactor();
  const int guard = s.maxPointSize / 2 + s.closingRadius + 1;
  const int binnedWidth = eye.width * bin + 2 * guard, binnedHeight = eye.height * bin + 2 * guard;
  GLint maxViewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  const int need = std::max({binnedWidth, binnedHeight, outputEye.width, outputEye.height});
  if (outputEye.width < 1 || outputEye.height < 1 || binnedWidth > maxViewport[0] || binnedHeight > maxViewport[1] ||
      outputEye.width > maxViewport[0] || outputEye.height > maxViewport[1])
    throw Error("eye size " + std::to_string(outputEye.width) + "x" + std::to_string(outputEye.height) + " needs a " +
                std::to_string(need) + " pixel target, beyond GL_MAX_VIEWPORT_DIMS " + std::to_string(maxViewport[0]) + "x" +
                std::to_string(maxViewport[1]));
  ensureTargets(eye.width, eye.height, binnedWidth, binnedHeight, outputEye.width, outputEye.height);
  outputWidth_ = outputEye.width;
  outputHeight_ = outputEye.height;

  EyeCamera binned = eye;
  binned.width *= bin;
  binned.height *= bin;
  const double farDistance = farFieldDistance(params, eye);
  const std::vector<int> chosen = selectHypotheses(params, eye.pose, s.hypotheses);
  const glm::mat3 worldToEye(glm::mat3_cast(glm::conjugate(glm::quat(eye.pose.orientation))));
  const glm::vec3 eyePosition(eye.pose.position);
  EyeStats stats;
  vao_.bind();
  glDisable(GL_BLEND);

  // All hypotheses splat into one RGBA32F target, hypothesis slot k into channel k; the depth buffer is cleared for
  // each, so each channel keeps its own nearest.
  const auto frameStart = std::chrono::steady_clock::now();
  for (size_t slot = 0; slot < chosen.size(); ++slot) {
    const int k = chosen[slot];
    const PanoramaId id = kPanoramas[static_cast<size_t>(k)];
    const GpuPanorama& pano = dataset_.panorama(k);
    const TileGrid& grid = pano.tilesFor(s.depthDownsample);
    const TileSelection tiles = selectTiles(params, id, grid, pano.depth.width(), pano.depth.height(), binned, guard,
                                            s.cullTiles, s.skipFarField, farDistance);
    stats.tilesDrawn += tiles.drawnTiles;
    stats.tilesCulled += tiles.culledByFrustum;
    stats.tilesFarField += tiles.skippedFarField;

    timer_->begin("splat");
    splatA_.framebuffer.bind();
    glViewport(0, 0, binnedWidth, binnedHeight);
    if (slot == 0) {
      const GLfloat empty[4] = {kEmptyDistance, kEmptyDistance, kEmptyDistance, kEmptyDistance};
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glClearBufferfv(GL_COLOR, 0, empty);
    }
    glColorMask(slot == 0, slot == 1, slot == 2, slot == 3);
    glDepthMask(GL_TRUE);
    glClearDepthf(1.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    splat_.use();
    setSosGeometry(splat_, "uSos", params);
    splat_.set("uPanorama", panoramaVector(id));
    pano.depth.bind(0);
    splat_.set("uDepth", 0);
    splat_.set("uInverseDepth", glm::vec2(static_cast<float>(dataset_.inverseScale()), static_cast<float>(dataset_.inverseOffset())));
    splat_.set("uDepthSize", glm::ivec2(pano.depth.width(), pano.depth.height()));
    splat_.set("uFactor", s.depthDownsample);
    splat_.set("uSampleGrid", glm::ivec2(grid.samplesX, grid.samplesY));
    splat_.set("uTileSize", kTileSize);
    splat_.set("uTilesX", grid.tilesX);
    splat_.set("uEye.worldToEye", worldToEye);
    splat_.set("uEye.position", eyePosition);
    splat_.set("uEye.tangents", tangents(eye.fov));
    splat_.set("uEye.size", glm::vec2(binnedWidth, binnedHeight));
    splat_.set("uEye.offset", glm::vec2(guard, guard));
    splat_.set("uFarDistance", static_cast<float>(std::min(farDistance, 1e30)));
    splat_.set("uSkipFar", s.skipFarField ? 1 : 0);
    splat_.set("uMaxPointSize", static_cast<float>(s.maxPointSize));
    for (const TileRun& run : tiles.runs) glDrawArrays(GL_POINTS, run.first * kTileSize * kTileSize, run.count * kTileSize * kTileSize);
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    timer_->end();
  }

  {
    timer_->begin("closing");
    const RenderTarget* current = &splatA_;
    if (s.closingRadius > 0) {
      const std::string radius = "RADIUS " + std::to_string(s.closingRadius);
      const Program& minPass = programs_.get("fullscreen.vert", "closing.frag", {radius});
      const Program& maxPass = programs_.get("fullscreen.vert", "closing.frag", {radius, "TAKE_MAX"});
      const glm::vec2 across(1.0f / static_cast<float>(binnedWidth), 0.0f), down(0.0f, 1.0f / static_cast<float>(binnedHeight));
      const struct {
        const Program* program;
        glm::vec2 step;
      } passes[4] = {{&minPass, across}, {&minPass, down}, {&maxPass, across}, {&maxPass, down}};
      for (const auto& pass : passes) {
        const RenderTarget& into = current == &splatA_ ? splatB_ : splatA_;
        pass.program->use();
        current->texture.bind(0);
        pass.program->set("uInput", 0);
        pass.program->set("uStep", pass.step);
        drawFullscreen(into);
        current = &into;
      }
    }
    reduce_.use();
    current->texture.bind(0);
    reduce_.set("uInput", 0);
    reduce_.set("uBin", bin);
    reduce_.set("uOffset", guard);
    drawFullscreen(hypotheses_);
    timer_->end();
  }

  timer_->begin("merge");
  const Program& merge_ = programs_.get("fullscreen.vert", "lookup_merge.frag", mergeDefines(s));
  merge_.use();
  setSosGeometry(merge_, "uSos", params);
  merge_.set("uEyeToWorld", glm::mat3(glm::mat3_cast(glm::quat(eye.pose.orientation))));
  merge_.set("uEyePosition", eyePosition);
  merge_.set("uTangents", tangents(eye.fov));
  merge_.set("uSize", glm::vec2(eye.width, eye.height));
  for (int slot = 0; slot < 4; ++slot) {
    const int k = chosen[static_cast<size_t>(std::min<int>(slot, static_cast<int>(chosen.size()) - 1))];
    const std::string n = std::to_string(slot);
    merge_.set("uPanorama[" + n + "]", panoramaVector(kPanoramas[static_cast<size_t>(k)]));
    dataset_.panorama(k).color.bind(4 + slot);
    dataset_.panorama(k).depth.bind(8 + slot);
    merge_.set("uColor" + n, 4 + slot);
    merge_.set("uDepth" + n, 8 + slot);
  }
  hypotheses_.texture.bind(0);
  merge_.set("uHypotheses", 0);
  merge_.set("uInverseDepth", glm::vec2(static_cast<float>(dataset_.inverseScale()), static_cast<float>(dataset_.inverseOffset())));
  merge_.set("uBeta", static_cast<float>(s.beta));
  merge_.set("uTolerance", static_cast<float>(s.depthTolerance));
  merge_.set("uFarDistance", static_cast<float>(std::min(farDistance, 1e30)));
  merge_.set("uSkipFar", s.skipFarField ? 1 : 0);
  drawFullscreen(mergeColor_);
  timer_->end();

  timer_->begin("holefill");
  count_.use();
  count_.set("uInput", 0);
  const Texture2D* countInput = &mergeColor_.texture;
  for (size_t i = 0; i < counts_.size(); ++i) {
    countInput->bind(0);
    count_.set("uFirst", i == 0 ? 1 : 0);
    drawFullscreen(counts_[i]);
    countInput = &counts_[i].texture;
  }
  if (s.holeFill) {
    premultiply_.use();
    mergeColor_.texture.bind(0);
    mergeDistance_.bind(1);
    premultiply_.set("uColor", 0);
    premultiply_.set("uDistance", 1);
    drawFullscreen(pyramid_[0]);
    push_.use();
    push_.set("uFine", 0);
    for (size_t l = 1; l < pyramid_.size(); ++l) {
      pyramid_[l - 1].texture.bind(0);
      drawFullscreen(pyramid_[l]);
    }
    pull_.use();
    pull_.set("uFine", 0);
    pull_.set("uCoarse", 1);
    for (size_t l = pyramid_.size() - 1; l-- > 0;) {
      pyramid_[l].texture.bind(0);
      (l + 1 == pyramid_.size() - 1 ? pyramid_[l + 1] : pulled_[l + 1]).texture.bind(1);
      drawFullscreen(pulled_[l]);
    }
  }
  composite_.use();
  mergeColor_.texture.bind(0);
  (pyramid_.size() > 1 ? pulled_[0] : pyramid_[0]).texture.bind(1);
  composite_.set("uColor", 0);
  composite_.set("uFilled", 1);
  composite_.set("uFill", s.holeFill && pyramid_.size() > 1 ? 1 : 0);
  drawFullscreen(compositeTarget_);
  timer_->end();

  timer_->begin("resolve");
  resolve_.use();
  compositeTarget_.texture.bind(0);
  resolve_.set("uImage", 0);
  drawFullscreen(output_);
  timer_->end();

  stats.stageMs = timer_->collect();
  stats.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count();
  // A timer query can come back absurd (seen on llvmpipe for the very first one); the frame's wall time bounds it.
  if (stats.totalMs() > 1.5 * stats.wallMs + 1.0) {
    for (auto& [stage, ms] : stats.stageMs) ms = 0.0;
    stats.stageMs["unattributed"] = stats.wallMs;
  }
  stats.holeFraction = countHoles() / (static_cast<double>(eye.width) * eye.height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  SOSVR_GL_CHECK("SosRenderer::renderEye");
  return stats;
}

double SosRenderer::renderFloor(const EyeCamera& eye) {
  if (floorTarget_.width != eye.width || floorTarget_.height != eye.height)
    floorTarget_ = makeRenderTarget(GL_RGBA16F, eye.width, eye.height, "floor");
  const Program& floor = programs_.get("fullscreen.vert", "floor.frag");
  vao_.bind();
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  timer_->begin("floor");
  floor.use();
  floor.set("uEyeToWorld", glm::mat3(glm::mat3_cast(glm::quat(eye.pose.orientation))));
  floor.set("uTangents", tangents(eye.fov));
  floor.set("uSize", glm::vec2(eye.width, eye.height));
  floor.set("uColor", 0);
  for (int k = 0; k < 4; ++k) {
    dataset_.panorama(k).color.bind(0);
    drawFullscreen(floorTarget_);
  }
  timer_->end();
  const auto ms = timer_->collect();
  const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // A query that disagrees with the wall clock by more than half is a driver artefact, not a measurement.
  return std::abs(ms.at("floor") - wall) > 0.5 * wall ? wall : ms.at("floor");
}

double SosRenderer::countHoles() {
  if (counts_.empty()) {
    const auto holes = readHoles();
    return static_cast<double>(std::count(holes.begin(), holes.end(), 1));
  }
  counts_.back().framebuffer.bind();
  float value[4] = {0, 0, 0, 0};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, value);
  return value[0];
}

ColorImage SosRenderer::readColor() const { return readSrgb8Color(output_.framebuffer, outputWidth_, outputHeight_); }

DepthImage SosRenderer::readDistance() const {
  const int w = mergeColor_.width, h = mergeColor_.height;
  std::vector<float> rgba(static_cast<size_t>(w) * h * 4);
  mergeColor_.framebuffer.bind();
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  DepthImage out(w, h);
  for (size_t i = 0; i < out.values.size(); ++i) out.values[i] = rgba[i * 4] >= 1e30f ? INFINITY : rgba[i * 4];
  return out;
}

std::vector<std::uint8_t> SosRenderer::readHoles() const {
  const int w = mergeColor_.width, h = mergeColor_.height;
  std::vector<float> rgba(static_cast<size_t>(w) * h * 4);
  mergeColor_.framebuffer.bind();
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  std::vector<std::uint8_t> out(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < out.size(); ++i) out[i] = rgba[i * 4 + 3] < 0.5f ? 1 : 0;
  return out;
}

std::size_t SosRenderer::targetMemoryBytes() const {
  std::size_t bytes = 0;
  auto add = [&](const RenderTarget& t) {
    if (t.texture) bytes += static_cast<size_t>(t.width) * t.height * bytesPerPixel(t.texture.internalFormat());
  };
  add(splatA_);
  add(splatB_);
  bytes += static_cast<size_t>(splatA_.width) * splatA_.height * 4;  // depth renderbuffer
  add(hypotheses_);
  add(mergeColor_);
  bytes += static_cast<size_t>(mergeColor_.width) * mergeColor_.height * 4;
  for (const auto& t : pyramid_) add(t);
  for (const auto& t : pulled_) add(t);
  for (const auto& t : counts_) add(t);
  add(compositeTarget_);
  add(output_);
  return bytes;
}

}  // namespace sosvr::gles
