#include "sosvr/gles/splat_pass.hpp"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/geometry/render_geometry.hpp"
#include "sosvr/gles/no_distance.hpp"

namespace sosvr::gles {

SplatPass::Bound::Bound(Program p)
    : program(std::move(p)),
      sos(program, "uSos"),
      depthDecoding(program),
      panorama(program, "uPanorama"),
      depth(program, "uDepth"),
      factor(program, "uFactor"),
      tileSize(program, "uTileSize"),
      tilesX(program, "uTilesX"),
      skipFar(program, "uSkipFar"),
      depthSize(program, "uDepthSize"),
      sampleGrid(program, "uSampleGrid"),
      worldToEye(program, "uEye.worldToEye"),
      eyePosition(program, "uEye.position"),
      tangents(program, "uEye.tangents"),
      size(program, "uEye.size"),
      offset(program, "uEye.offset"),
      farDistance(program, "uFarDistance"),
      maxPointSize(program, "uMaxPointSize"),
      grow(program, "uGrow") {}

SplatPass::SplatPass(const GpuSosDataset& dataset, const RenderSettings& expected) : dataset_(dataset), datasetDefines_(datasetDefines(dataset)) {
  splat_.get(defines(expected.splatTargets));  // now, so that a broken driver fails at construction rather than mid-frame
}

std::vector<std::string> SplatPass::defines(SplatTargets targets) const {
  std::vector<std::string> out = datasetDefines_;
  if (targets == SplatTargets::Packed) out.emplace_back("PACKED");
  return out;
}

const SplatPass::Bound& SplatPass::prepare(ProgramVariants<Bound>& variants, SplatTargets targets, const EyeCamera& binned,
                                           float guard, int k, const TileGrid& grid, const RenderSettings& s,
                                           double farDistance) {
  const Bound& b = variants.get(defines(targets));
  const GpuPanorama& pano = dataset_.panorama(k);
  b.program.use();
  b.sos.set(dataset_.params());
  b.depthDecoding.set(dataset_);
  b.panorama.set(panoramaVector(kPanoramas[static_cast<size_t>(k)]));
  pano.depth.bind(0);
  b.depth.set(0);
  b.depthSize.set(glm::ivec2(pano.depth.width(), pano.depth.height()));
  b.factor.set(s.depthDownsample);
  b.sampleGrid.set(glm::ivec2(grid.samplesX, grid.samplesY));
  b.tileSize.set(kTileSize);
  b.tilesX.set(grid.tilesX);
  b.worldToEye.set(glm::mat3(glm::mat3_cast(glm::conjugate(glm::quat(binned.pose.orientation)))));
  b.eyePosition.set(glm::vec3(binned.pose.position));
  b.tangents.set(fovTangents(binned.fov));
  b.size.set(glm::vec2(binned.width, binned.height));
  b.offset.set(glm::vec2(guard, guard));
  b.farDistance.set(static_cast<float>(std::min<double>(farDistance, kFiniteLimit)));
  b.skipFar.set(s.skipFarField ? 1 : 0);
  b.maxPointSize.set(static_cast<float>(s.maxPointSize));
  b.grow.set(static_cast<float>(2 * s.closingRadius));
  return b;
}

SplatPass::Result SplatPass::draw(EyeTargets& targets, const EyeCamera& eye, int k, int slot, const RenderSettings& s,
                                  double farDistance, FragmentCounter* counter, CountReduction* reduction) {
  const EyeLayout& layout = targets.layout;
  const bool packed = layout.splatTargets == SplatTargets::Packed;
  const GpuPanorama& pano = dataset_.panorama(k);
  const TileGrid& grid = pano.tilesFor(s.depthDownsample);
  // The splat target's camera: the eye binned, inside the guard band.
  EyeCamera binned = eye;
  binned.width *= layout.bin;
  binned.height *= layout.bin;
  Result result;
  result.tiles = selectTiles(dataset_.params(), kPanoramas[static_cast<size_t>(k)], grid, pano.depth.width(), pano.depth.height(),
                             binned, layout.guard, s.cullTiles, s.skipFarField, farDistance);
  binned.width = layout.binnedWidth();
  binned.height = layout.binnedHeight();
  auto drawTiles = [&] {
    for (const TileRun& run : result.tiles.runs)
      glDrawArrays(GL_POINTS, run.first * kTileSize * kTileSize, run.count * kTileSize * kTileSize);
  };

  targets.splat.framebuffer.bind();
  glViewport(0, 0, binned.width, binned.height);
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
  prepare(splat_, layout.splatTargets, binned, static_cast<float>(layout.guard), k, grid, s, farDistance);
  drawTiles();
  glDisable(GL_DEPTH_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  std::uint64_t points = 0;
  for (const TileRun& run : result.tiles.runs) points += static_cast<std::uint64_t>(run.count) * kTileSize * kTileSize;
  result.work.draws = result.tiles.runs.size();
  if (counter && reduction) {
    counter->begin(binned.width, binned.height);
    prepare(count_, layout.splatTargets, binned, static_cast<float>(layout.guard), k, grid, s, farDistance);
    drawTiles();
    result.work.fragments = counter->end(*reduction);
  }
  // Each point reads one depth texel; each fragment tests and writes the depth buffer (and one float channel, packed).
  const std::uint64_t depthTexel = bytesPerTexel(pano.depth.internalFormat());
  const std::uint64_t depthBytes = bytesPerTexel(layout.depthFormat());
  const std::uint64_t channelBytes = packed ? bytesPerTexel(layout.distanceFormat()) / 4 : 0;
  result.work.bytesRead = points * depthTexel + result.work.fragments * depthBytes;
  result.work.bytesWritten = result.work.fragments * (depthBytes + channelBytes);
  return result;
}

}  // namespace sosvr::gles
