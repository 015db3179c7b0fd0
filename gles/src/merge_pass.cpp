#include "sosvr/gles/merge_pass.hpp"

#include "sosvr/gles/hidden_area_pass.hpp"

#include <algorithm>

#include "sosvr/core/error.hpp"

#include "sosvr/gles/closing_pass.hpp"
#include "sosvr/gles/no_distance.hpp"
#include "sosvr/gles/pass_state.hpp"

namespace sosvr::gles {

namespace {

// Texture units: the hypotheses on 0, slot k's colour on 4 + k and its depth on 8 + k.
constexpr int kColorUnit = 4, kDepthUnit = 8;

int filterTaps(LookupFilter filter) {
  switch (filter) {
    case LookupFilter::Nearest: return 1;
    case LookupFilter::Bilinear: return 4;
    case LookupFilter::Bicubic: return 16;
  }
  return 16;
}

}  // namespace

MergePass::Bound::Bound(Program p)
    : program(std::move(p)),
      sos(program, "uSos"),
      eye(program),
      depthDecoding(program),
      eyePosition(program, "uEyePosition"),
      hypotheses(program, "uHypotheses"),
      skipFar(program, "uSkipFar"),
      beta(program, "uBeta"),
      tolerance(program, "uTolerance"),
      farDistance(program, "uFarDistance") {
  for (int slot = 0; slot < 4; ++slot) {
    const std::string n = std::to_string(slot);
    panorama[static_cast<size_t>(slot)] = Uniform<glm::vec2>(program, "uPanorama[" + n + "]");
    color[static_cast<size_t>(slot)] = Uniform<int>(program, "uColor" + n);
    depth[static_cast<size_t>(slot)] = Uniform<int>(program, "uDepth" + n);
  }
}

MergePass::MergePass(const GpuSosDataset& dataset, const RenderSettings& expected) : dataset_(dataset), datasetDefines_(datasetDefines(dataset)) {
  requireColorLevels(expected);
  if (expected.classifyPixels) variants_.get(defines(expected, "kClassFar"));
  variants_.get(defines(expected, "kClassAll"));
}

std::vector<std::string> MergePass::defines(const RenderSettings& s, const char* mergeClass) const {
  std::vector<std::string> out = datasetDefines_;
  out.push_back("HYPOTHESES " + std::to_string(s.hypotheses));
  out.push_back("REFINE " + std::to_string(s.refineIterations));
  out.push_back(std::string("FILTER ") + (s.filter == LookupFilter::Nearest    ? "kFilterNearest"
                                          : s.filter == LookupFilter::Bilinear ? "kFilterBilinear"
                                                                               : "kFilterBicubic"));
  out.push_back(std::string("MERGE_CLASS ") + mergeClass);
  out.push_back(std::string("FOOTPRINT ") + (s.footprint == Footprint::Off ? "kFootprintOff" : "kFootprintTrilinear"));
  return out;
}

void MergePass::requireColorLevels(const RenderSettings& s) const {
  if (s.footprint != Footprint::Off && dataset_.colorLevels() != ColorLevels::MipChain)
    throw Error("footprint " + std::string(footprintName(s.footprint)) +
                " reads the colour mip chain, but the dataset was uploaded without it (GpuSosDataset: ColorLevels::MipChain)");
}

StageWork MergePass::draw(EyeTargets& targets, const EyeCamera& eye, const RenderSettings& s, const std::vector<int>& chosen,
                          double farDistance, FragmentCounter* counter, CountReduction* reduction) {
  requireColorLevels(s);
  const SosParams& params = dataset_.params();
  // What a draw under the stencil test (ref, mask) shades, where counted.
  auto shaded = [&](GLint ref, GLuint mask) -> std::uint64_t {
    return counter && reduction ? counter->countStencil(targets.classes, eye.width, eye.height, ref, mask, *reduction) : 0;
  };
  // The shader's four slots; with fewer hypotheses the last one fills the unused slots (never read).
  std::array<int, 4> panoramaOfSlot{};
  for (int slot = 0; slot < 4; ++slot) {
    const int k = panoramaOfSlot[static_cast<size_t>(slot)] = chosen[static_cast<size_t>(std::min<int>(slot, static_cast<int>(chosen.size()) - 1))];
    dataset_.panorama(k).color.bind(kColorUnit + slot);
    dataset_.panorama(k).depth.bind(kDepthUnit + slot);
  }
  targets.hypotheses.texture.bind(0);
  targets.merge.framebuffer.bind();
  glViewport(0, 0, eye.width, eye.height);
  auto drawClass = [&](const char* mergeClass) {
    const Bound& b = variants_.get(defines(s, mergeClass));
    b.program.use();
    b.sos.set(params);
    b.eye.set(eye);
    b.eyePosition.set(glm::vec3(eye.pose.position));
    for (size_t slot = 0; slot < 4; ++slot) {
      b.panorama[slot].set(panoramaVector(kPanoramas[static_cast<size_t>(panoramaOfSlot[slot])]));
      b.color[slot].set(kColorUnit + static_cast<int>(slot));
      b.depth[slot].set(kDepthUnit + static_cast<int>(slot));
    }
    b.hypotheses.set(0);
    b.depthDecoding.set(dataset_);
    b.beta.set(static_cast<float>(s.beta));
    b.tolerance.set(static_cast<float>(s.depthTolerance));
    b.farDistance.set(static_cast<float>(std::min<double>(farDistance, kFiniteLimit)));
    b.skipFar.set(s.skipFarField ? 1 : 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  };
  // Texel reads per fragment: per hypothesis its depth (4 by direction; up to 5 per refinement step by inverse map)
  // and the filter's colour taps; the whole merge also reads the hypotheses; a classified draw tests the stencil.
  const std::uint64_t depthTexel = bytesPerTexel(dataset_.panorama(chosen[0]).depth.internalFormat());
  const std::uint64_t colorTexel = bytesPerTexel(dataset_.panorama(chosen[0]).color.internalFormat());
  // The footprint lookup adds one trilinear read (2 levels x 4 texels) to the filter's taps.
  const std::uint64_t footprintTaps = s.footprint == Footprint::Trilinear ? 8 : 0;
  const std::uint64_t taps = (static_cast<std::uint64_t>(filterTaps(s.filter)) + footprintTaps) * colorTexel;
  const std::uint64_t hyp = static_cast<std::uint64_t>(s.hypotheses);
  const std::uint64_t stencil = s.classifyPixels ? bytesPerTexel(GL_STENCIL_INDEX8) : 0;
  const std::uint64_t farIn = stencil + hyp * (4 * depthTexel + taps);
  const std::uint64_t allIn = stencil + bytesPerTexel(targets.layout.distanceFormat()) +
                              hyp * (static_cast<std::uint64_t>(std::max(4, 5 * s.refineIterations)) * depthTexel + taps);
  const std::uint64_t out = bytesPerTexel(GL_RGBA16F) + bytesPerTexel(GL_R32F);
  const ScopedPassState state(PassState::Stencil);
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0x00);
  if (!s.classifyPixels) {  // the stencil only to leave the lens's hidden pixels alone
    glStencilFunc(GL_EQUAL, 0, kHiddenBit);
    drawClass("kClassAll");
    return drawWork(shaded(0, kHiddenBit), out, allIn);
  }
  // The class bits only: the closing's mask bits lie between them.
  glStencilFunc(GL_EQUAL, 0, kClassBits);
  drawClass("kClassFar");
  glStencilFunc(GL_EQUAL, kFiniteClass, kClassBits);
  drawClass("kClassAll");
  StageWork work = drawWork(shaded(0, kClassBits), out, farIn);
  work += drawWork(shaded(kFiniteClass, kClassBits), out, allIn);
  return work;
}

}  // namespace sosvr::gles
