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
#include "sosvr/gles/no_distance.hpp"
#include "sosvr/gles/readback.hpp"
#include "sosvr/gles/sos_uniforms.hpp"
#include "sosvr/gles/tile_culling.hpp"

namespace sosvr::gles {

namespace {

// The merge's classes in the stencil: 1 where any hypothesis holds a distance, 0 where none does (far field).
constexpr GLint kFiniteClass = 1;

glm::vec4 tangents(const Fov& fov) {
  return {static_cast<float>(std::tan(fov.angleLeft)), static_cast<float>(std::tan(fov.angleRight)),
          static_cast<float>(std::tan(fov.angleUp)), static_cast<float>(std::tan(fov.angleDown))};
}

}  // namespace

std::vector<std::string> SosRenderer::mergeDefines(const RenderSettings& s, const char* mergeClass) const {
  std::vector<std::string> defines = depthDefines_;
  defines.push_back("HYPOTHESES " + std::to_string(s.hypotheses));
  defines.push_back("REFINE " + std::to_string(s.refineIterations));
  defines.push_back(std::string("FILTER ") + (s.filter == LookupFilter::Nearest    ? "kFilterNearest"
                                              : s.filter == LookupFilter::Bilinear ? "kFilterBilinear"
                                                                                   : "kFilterBicubic"));
  defines.push_back(std::string("MERGE_CLASS ") + mergeClass);
  return defines;
}

double EyeStats::totalMs() const {
  double total = 0.0;
  for (const auto& [stage, ms] : stageMs) total += ms;
  return total;
}

SosRenderer::SosRenderer(const GpuSosDataset& dataset) : dataset_(dataset) {
  if (dataset.depthFormat() == GpuDepthFormat::InverseU16) depthDefines_.emplace_back("DEPTH_U16");
  // The default variants now, so that a broken driver fails at construction rather than mid-frame.
  splatProgram(RenderSettings{}.splatTargets);
  for (const char* c : {"kClassFar", "kClassAll"}) programs_.get("fullscreen.vert", "lookup_merge.frag", mergeDefines(RenderSettings{}, c));
  programs_.get("fullscreen.vert", "close_reduce.frag", {"RADIUS 2", "BIN 2", "PACKED"});
  pull_ = buildProgram("fullscreen.vert", "hole_pull.frag");
  composite_ = buildProgram("fullscreen.vert", "hole_composite.frag");
  resolve_ = buildProgram("fullscreen.vert", "resolve.frag");
  count_ = buildProgram("fullscreen.vert", "hole_count.frag");
  vao_ = VertexArray();
  timer_ = std::make_unique<StageTimer>();
  GLfloat pointRange[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, pointRange);
  largestPoint_ = static_cast<int>(pointRange[1]);
}

void SosRenderer::setDepthDecoding(const Program& program) const {
  if (dataset_.depthFormat() == GpuDepthFormat::InverseU16)
    program.set("uInverseDepth", glm::vec2(static_cast<float>(dataset_.inverseScale()), static_cast<float>(dataset_.inverseOffset())));
}

const Program& SosRenderer::splatProgram(SplatTargets targets) {
  std::vector<std::string> defines = depthDefines_;
  if (targets == SplatTargets::Packed) defines.emplace_back("PACKED");
  return programs_.get("splat.vert", "splat.frag", defines);
}

void SosRenderer::ensureTargets(SplatTargets targets, int eyeWidth, int eyeHeight, int binnedWidth, int binnedHeight,
                                int outputWidth, int outputHeight) {
  const bool packed = targets == SplatTargets::Packed;
  if (splatColor_.width != binnedWidth || splatColor_.height != binnedHeight || packed != static_cast<bool>(splatColor_.texture)) {
    splatColor_ = RenderTarget{};
    splatDepth_ = Texture2D();
    splatDepth_.allocate(GL_DEPTH_COMPONENT32F, binnedWidth, binnedHeight).setFilter(GL_NEAREST, GL_NEAREST).setLabel("splat depth");
    if (packed) {
      splatColor_ = makeRenderTarget(GL_RGBA32F, binnedWidth, binnedHeight, "splat distances");
      splatColor_.framebuffer.attach(GL_DEPTH_ATTACHMENT, splatDepth_).requireComplete("splat target");
    } else {
      splatColor_.framebuffer = Framebuffer();
      splatColor_.framebuffer.attach(GL_DEPTH_ATTACHMENT, splatDepth_).setDrawBuffers({GL_NONE}).setLabel("splat target");
      splatColor_.framebuffer.requireComplete("splat target");
    }
    splatColor_.width = binnedWidth;
    splatColor_.height = binnedHeight;
  }
  if (mergeColor_.width != eyeWidth || mergeColor_.height != eyeHeight || !hypotheses_.texture) {
    classes_ = Renderbuffer();
    classes_.allocate(GL_STENCIL_INDEX8, eyeWidth, eyeHeight).setLabel("pixel classes");
    hypotheses_ = makeRenderTarget(GL_RGBA32F, eyeWidth, eyeHeight, "hypotheses");
    hypotheses_.framebuffer.attach(GL_STENCIL_ATTACHMENT, classes_).requireComplete("hypotheses target");
    mergeColor_ = makeRenderTarget(GL_RGBA16F, eyeWidth, eyeHeight, "merge colour");
    mergeDistance_ = Texture2D();
    mergeDistance_.allocate(GL_R32F, eyeWidth, eyeHeight).setFilter(GL_NEAREST, GL_NEAREST).setLabel("merge distance");
    mergeColor_.framebuffer.attach(GL_COLOR_ATTACHMENT1, mergeDistance_).setDrawBuffers({GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1});
    mergeColor_.framebuffer.attach(GL_STENCIL_ATTACHMENT, classes_).requireComplete("merge target");
    pyramid_.clear();
    pulled_.clear();
    pyramid_.emplace_back();  // level 0: the merge target itself
    pulled_.emplace_back();
    for (int w = eyeWidth, h = eyeHeight; w > 1 || h > 1;) {
      w = (w + 1) / 2, h = (h + 1) / 2;
      pyramid_.push_back(makeRenderTarget(GL_RGBA16F, w, h, "push level", GL_LINEAR));
      // The top level is its own pull; level 0's pull is folded into the composite.
      pulled_.push_back(w > 1 || h > 1 ? makeRenderTarget(GL_RGBA16F, w, h, "pull level", GL_LINEAR) : RenderTarget{});
    }
    counts_.clear();
    for (int w = eyeWidth, h = eyeHeight; w > 1 || h > 1;) {
      w = (w + 3) / 4, h = (h + 3) / 4;
      counts_.push_back(makeRenderTarget(GL_R32F, w, h, "hole count"));
    }
  }
  const bool scaled = outputWidth != eyeWidth || outputHeight != eyeHeight;
  if (!scaled) compositeTarget_ = RenderTarget{};
  else if (compositeTarget_.width != eyeWidth || compositeTarget_.height != eyeHeight)
    compositeTarget_ = makeRenderTarget(GL_RGBA16F, eyeWidth, eyeHeight, "composite", GL_LINEAR);  // bilinear: resolve resamples it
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
  // The closing's min filter grows every point by the closing radius on each side.
  if (s.maxPointSize + 2 * s.closingRadius > largestPoint_)
    throw Error("max point size " + std::to_string(s.maxPointSize) + " plus twice the closing radius " + std::to_string(s.closingRadius) +
                " exceeds this driver's largest point, " + std::to_string(largestPoint_) + " pixels");
  ensureTargets(s.splatTargets, eye.width, eye.height, binnedWidth, binnedHeight, outputEye.width, outputEye.height);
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

  const auto frameStart = std::chrono::steady_clock::now();
  {
    hypotheses_.framebuffer.bind();
    const GLfloat empty[4] = {kNoDistance, kNoDistance, kNoDistance, kNoDistance};
    const GLint noClass = 0;
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilMask(0xFF);
    glClearBufferfv(GL_COLOR, 0, empty);
    glClearBufferiv(GL_STENCIL, 0, &noClass);
  }
  const bool packed = s.splatTargets == SplatTargets::Packed;
  std::vector<std::string> closeDefines = {"RADIUS " + std::to_string(s.closingRadius), "BIN " + std::to_string(bin)};
  if (packed) closeDefines.emplace_back("PACKED");
  const Program& closeReduce = programs_.get("fullscreen.vert", "close_reduce.frag", closeDefines);
  const Program& splat = splatProgram(s.splatTargets);
  // Closes what the splat target holds into the hypotheses (all four channels, or `slot`'s) and writes the stencil
  // class where any distance landed.
  auto closeInto = [&](int slot) {
    timer_->begin("closing");
    closeReduce.use();
    (packed ? splatColor_.texture : splatDepth_).bind(0);
    closeReduce.set("uSplat", 0);
    closeReduce.set("uOffset", guard);
    if (slot >= 0) glColorMask(slot == 0, slot == 1, slot == 2, slot == 3);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, kFiniteClass, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilMask(0xFF);
    drawFullscreen(hypotheses_);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    timer_->end();
  };
  // Packed: every hypothesis into its channel of one target (the depth buffer cleared for each, so each channel keeps
  // its own nearest), closed once. Sequential: one hypothesis at a time through the depth buffer, each closed into its
  // channel of the hypotheses.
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
    splatColor_.framebuffer.bind();
    glViewport(0, 0, binnedWidth, binnedHeight);
    if (packed && slot == 0) {
      const GLfloat none[4] = {kNoDistance, kNoDistance, kNoDistance, kNoDistance};
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glClearBufferfv(GL_COLOR, 0, none);
    }
    if (packed) glColorMask(slot == 0, slot == 1, slot == 2, slot == 3);
    glDepthMask(GL_TRUE);
    glClearDepthf(1.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    splat.use();
    setSosGeometry(splat, "uSos", params);
    splat.set("uPanorama", panoramaVector(id));
    pano.depth.bind(0);
    splat.set("uDepth", 0);
    setDepthDecoding(splat);
    splat.set("uDepthSize", glm::ivec2(pano.depth.width(), pano.depth.height()));
    splat.set("uFactor", s.depthDownsample);
    splat.set("uSampleGrid", glm::ivec2(grid.samplesX, grid.samplesY));
    splat.set("uTileSize", kTileSize);
    splat.set("uTilesX", grid.tilesX);
    splat.set("uEye.worldToEye", worldToEye);
    splat.set("uEye.position", eyePosition);
    splat.set("uEye.tangents", tangents(eye.fov));
    splat.set("uEye.size", glm::vec2(binnedWidth, binnedHeight));
    splat.set("uEye.offset", glm::vec2(guard, guard));
    splat.set("uFarDistance", static_cast<float>(std::min<double>(farDistance, kFiniteLimit)));
    splat.set("uSkipFar", s.skipFarField ? 1 : 0);
    splat.set("uMaxPointSize", static_cast<float>(s.maxPointSize));
    splat.set("uGrow", static_cast<float>(2 * s.closingRadius));
    for (const TileRun& run : tiles.runs) glDrawArrays(GL_POINTS, run.first * kTileSize * kTileSize, run.count * kTileSize * kTileSize);
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    timer_->end();
    if (!packed) closeInto(static_cast<int>(slot));
  }
  if (packed) closeInto(-1);

  timer_->begin("merge");
  merge(eye, s, chosen, farDistance);
  timer_->end();

  const bool scaled = outputEye.width != eye.width || outputEye.height != eye.height;
  timer_->begin("holefill");
  fillHoles(s, scaled);
  timer_->end();

  if (scaled) {
    timer_->begin("resolve");
    resolve_.use();
    compositeTarget_.texture.bind(0);
    resolve_.set("uImage", 0);
    drawFullscreen(output_);
    timer_->end();
  }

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

void SosRenderer::merge(const EyeCamera& eye, const RenderSettings& s, const std::vector<int>& chosen, double farDistance) {
  const SosParams& params = dataset_.params();
  // The shader's four slots; with fewer hypotheses the last one fills the unused slots (never read).
  int panoramaOfSlot[4];
  for (int slot = 0; slot < 4; ++slot) {
    const int k = panoramaOfSlot[slot] = chosen[static_cast<size_t>(std::min<int>(slot, static_cast<int>(chosen.size()) - 1))];
    dataset_.panorama(k).color.bind(4 + slot);
    dataset_.panorama(k).depth.bind(8 + slot);
  }
  hypotheses_.texture.bind(0);
  auto prepare = [&](const Program& program) {
    program.use();
    setSosGeometry(program, "uSos", params);
    program.set("uEyeToWorld", glm::mat3(glm::mat3_cast(glm::quat(eye.pose.orientation))));
    program.set("uEyePosition", glm::vec3(eye.pose.position));
    program.set("uTangents", tangents(eye.fov));
    program.set("uSize", glm::vec2(eye.width, eye.height));
    for (int slot = 0; slot < 4; ++slot) {
      const std::string n = std::to_string(slot);
      program.set("uPanorama[" + n + "]", panoramaVector(kPanoramas[static_cast<size_t>(panoramaOfSlot[slot])]));
      program.set("uColor" + n, 4 + slot);
      program.set("uDepth" + n, 8 + slot);
    }
    program.set("uHypotheses", 0);
    setDepthDecoding(program);
    program.set("uBeta", static_cast<float>(s.beta));
    program.set("uTolerance", static_cast<float>(s.depthTolerance));
    program.set("uFarDistance", static_cast<float>(std::min<double>(farDistance, kFiniteLimit)));
    program.set("uSkipFar", s.skipFarField ? 1 : 0);
  };
  const Program& all = programs_.get("fullscreen.vert", "lookup_merge.frag", mergeDefines(s, "kClassAll"));
  if (!s.classifyPixels) {
    prepare(all);
    drawFullscreen(mergeColor_);
    return;
  }
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0x00);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  const Program& far = programs_.get("fullscreen.vert", "lookup_merge.frag", mergeDefines(s, "kClassFar"));
  prepare(far);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  drawFullscreen(mergeColor_);
  prepare(all);
  glStencilFunc(GL_EQUAL, kFiniteClass, 0xFF);
  drawFullscreen(mergeColor_);
  glDisable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
}

void SosRenderer::fillHoles(const RenderSettings& s, bool scaled) {
  count_.use();
  count_.set("uInput", 0);
  const Texture2D* countInput = &mergeColor_.texture;
  for (size_t i = 0; i < counts_.size(); ++i) {
    countInput->bind(0);
    count_.set("uFirst", i == 0 ? 1 : 0);
    drawFullscreen(counts_[i]);
    countInput = &counts_[i].texture;
  }
  const size_t top = pyramid_.size() - 1;
  const bool fill = s.holeFill && top > 0;
  if (fill) {
    const Program& first = programs_.get("fullscreen.vert", "hole_push.frag", {"FIRST"});
    first.use();
    mergeColor_.texture.bind(0);
    mergeDistance_.bind(1);
    first.set("uColor", 0);
    first.set("uDistance", 1);
    drawFullscreen(pyramid_[1]);
    const Program& push = programs_.get("fullscreen.vert", "hole_push.frag");
    push.use();
    push.set("uFine", 0);
    for (size_t l = 2; l <= top; ++l) {
      pyramid_[l - 1].texture.bind(0);
      drawFullscreen(pyramid_[l]);
    }
    pull_.use();
    pull_.set("uFine", 0);
    pull_.set("uCoarse", 1);
    for (size_t l = top; l-- > 1;) {
      pyramid_[l].texture.bind(0);
      (l + 1 == top ? pyramid_[top] : pulled_[l + 1]).texture.bind(1);
      drawFullscreen(pulled_[l]);
    }
  }
  composite_.use();
  mergeColor_.texture.bind(0);
  if (fill) (top == 1 ? pyramid_[1] : pulled_[1]).texture.bind(1);
  composite_.set("uColor", 0);
  composite_.set("uCoarse", 1);
  composite_.set("uFill", fill ? 1 : 0);
  drawFullscreen(scaled ? compositeTarget_ : output_);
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
  for (size_t i = 0; i < out.values.size(); ++i) out.values[i] = rgba[i * 4] >= kFiniteLimit ? INFINITY : rgba[i * 4];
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
  auto add = [&](const RenderTarget& t) { bytes += t.bytes(); };
  if (splatDepth_) bytes += static_cast<size_t>(splatColor_.width) * splatColor_.height * bytesPerTexel(GL_DEPTH_COMPONENT32F);
  add(splatColor_);
  if (classes_) bytes += static_cast<size_t>(hypotheses_.width) * hypotheses_.height * bytesPerTexel(GL_STENCIL_INDEX8);
  add(hypotheses_);
  add(mergeColor_);
  if (mergeDistance_) bytes += static_cast<size_t>(mergeColor_.width) * mergeColor_.height * bytesPerTexel(GL_R32F);
  for (const auto& t : pyramid_) add(t);
  for (const auto& t : pulled_) add(t);
  for (const auto& t : counts_) add(t);
  add(compositeTarget_);
  add(output_);
  return bytes;
}

}  // namespace sosvr::gles
