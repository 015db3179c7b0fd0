#include "sosvr/gles/splat_pass.hpp"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/geometry/render_geometry.hpp"
#include "sosvr/gles/no_distance.hpp"
#include "sosvr/gles/pass_state.hpp"
#include "sosvr/gles/point_draw.hpp"
#include "sosvr/gles/point_raster.hpp"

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
      grow(program, "uGrow"),
      pointBase(program, "uPointBase"),
      rasterOffset(program, "uRasterOffset") {}

SplatPass::SplatPass(const GpuSosDataset& dataset, const RenderSettings& expected)
    : dataset_(dataset), datasetDefines_(datasetDefines(dataset)), rasterOffset_(measurePointRasterOffset()) {
  splat_.get(defines(expected.splatTargets));  // now, so that a broken driver fails at construction rather than mid-frame
}

std::vector<std::string> SplatPass::defines(SplatTargets targets, bool onePixel) const {
  std::vector<std::string> out = datasetDefines_;
  if (targets == SplatTargets::Packed) out.emplace_back("PACKED");
  if (onePixel) out.emplace_back("ONE_PIXEL");
  return out;
}

const SplatPass::Bound& SplatPass::prepare(ProgramVariants<Bound>& variants, SplatTargets targets, const EyeCamera& binned,
                                           float guard, int k, const TileGrid& grid, const RenderSettings& s,
                                           double farDistance, bool onePixel) {
  const Bound& b = variants.get(defines(targets, onePixel));
  const GpuPanorama& pano = dataset_.panorama(k);
  b.program.use();
  b.sos.set(dataset_.params());
  b.depthDecoding.set(dataset_);
  b.panorama.set(panoramaVector(kPanoramas[static_cast<size_t>(k)]));
  pano.depth.bind(0);
  b.depth.set(0);
  b.depthSize.set(glm::ivec2(pano.depth.width(), pano.depth.height()));
  setGrid(b, grid);
  b.tileSize.set(kTileSize);
  b.worldToEye.set(glm::mat3(glm::mat3_cast(glm::conjugate(glm::quat(binned.pose.orientation)))));
  b.eyePosition.set(glm::vec3(binned.pose.position));
  b.tangents.set(fovTangents(binned.fov));
  b.size.set(glm::vec2(binned.width, binned.height));
  b.offset.set(glm::vec2(guard, guard));
  b.farDistance.set(static_cast<float>(std::min<double>(farDistance, kFiniteLimit)));
  b.skipFar.set(s.skipFarField ? 1 : 0);
  b.maxPointSize.set(static_cast<float>(s.maxPointSize));
  b.grow.set(static_cast<float>(2 * s.closingRadius));
  b.rasterOffset.set(rasterOffset_);
  return b;
}

void SplatPass::setGrid(const Bound& b, const TileGrid& grid) {
  b.factor.set(grid.factor);
  b.sampleGrid.set(glm::ivec2(grid.samplesX, grid.samplesY));
  b.tilesX.set(grid.tilesX);
}

SplatPass::Lists SplatPass::listsFor(int k, const RenderSettings& s) const {
  Lists out;
  if (s.depthDownsample > 1 && s.edgeDensity == EdgeDensity::Full) out.split = &dataset_.depthEdges(k, s.depthDownsample);
  else if (s.listFiniteSamples) out.finite = dataset_.finiteSamples(k, s.depthDownsample);
  return out;
}

void SplatPass::buildLists(const RenderSettings& s) const {
  for (int k = 0; k < 4; ++k) listsFor(k, s);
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
  auto select = [&](const TileGrid& g, const std::function<bool(int)>& include) {
    return selectTiles(dataset_.params(), kPanoramas[static_cast<size_t>(k)], g, pano.depth.width(), pano.depth.height(), binned,
                       layout.guard, s.cullTiles, s.skipFarField, farDistance, include);
  };
  // Edge density full: the listed samples of both grids, each drawn indexed over the tiles that list any (both grids
  // start at texel 0; the index is the listed id, so the shader is the same).
  const Lists lists = listsFor(k, s);
  const GpuDepthEdges* split = lists.split;
  const TileGrid& fine = pano.tilesFor(1);
  auto listed = [](const SampleList& list) { return [&list](int tile) { return list.count(tile, 1) > 0; }; };
  result.tiles = select(grid, split ? listed(split->downsampled) : std::function<bool(int)>{});
  if (split) result.edgeTiles = select(fine, listed(split->full));
  binned.width = layout.binnedWidth();
  binned.height = layout.binnedHeight();
  auto drawListed = [](const Bound& b, const SampleList& list, const TileSelection& selection) {
    usePointIndices(b.pointBase);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, list.ids.id());
    for (const TileRun& run : selection.runs) {
      const std::uintptr_t first = list.tileStart[static_cast<size_t>(run.first)] * sizeof(GLuint);
      glDrawElements(GL_POINTS, static_cast<GLsizei>(list.count(run.first, run.count)), GL_UNSIGNED_INT, reinterpret_cast<const void*>(first));
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  };
  // Where tiles mix finite and infinite samples (a sky at infinity), only the finite ones are drawn, listed: the
  // others would be dropped by the vertex shader after their depth read. Same points, same order: exact.
  const SampleList* finite = lists.finite;
  auto drawTiles = [&](const Bound& b) {
    if (finite) {
      drawListed(b, *finite, result.tiles);
      return;
    }
    if (!split) {
      constexpr std::uint64_t perTile = kTileSize * kTileSize;
      for (const TileRun& run : result.tiles.runs)
        drawPointIds(b.pointBase, static_cast<std::uint64_t>(run.first) * perTile, static_cast<std::uint64_t>(run.count) * perTile);
      return;
    }
    drawListed(b, split->downsampled, result.tiles);
    setGrid(b, fine);
    drawListed(b, split->full, result.edgeTiles);
  };
  std::uint64_t points = 0;
  if (finite)
    for (const TileRun& run : result.tiles.runs) points += finite->count(run.first, run.count);
  else if (!split)
    for (const TileRun& run : result.tiles.runs) points += static_cast<std::uint64_t>(run.count) * kTileSize * kTileSize;
  else
    for (const auto& [list, selection] : {std::pair{&split->downsampled, &result.tiles}, std::pair{&split->full, &result.edgeTiles}})
      for (const TileRun& run : selection->runs) points += list->count(run.first, run.count);

  targets.splat.framebuffer.bind();
  glViewport(0, 0, binned.width, binned.height);
  if (packed && slot == 0) {
    const GLfloat none[4] = {kNoDistance, kNoDistance, kNoDistance, kNoDistance};
    glClearBufferfv(GL_COLOR, 0, none);
  }
  {
    const ScopedPassState state(PassState::Depth | PassState::ColorMask);
    if (packed) glColorMask(slot == 0, slot == 1, slot == 2, slot == 3);  // the slot's channel alone
    glClearDepthf(1.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    drawTiles(prepare(splat_, layout.splatTargets, binned, static_cast<float>(layout.guard), k, grid, s, farDistance));
  }

  result.work.draws = result.tiles.runs.size() + result.edgeTiles.runs.size();
  result.work.vertices = points;
  if (counter && reduction) {
    counter->begin(binned.width, binned.height);
    drawTiles(prepare(count_, layout.splatTargets, binned, static_cast<float>(layout.guard), k, grid, s, farDistance));
    result.work.fragments = counter->end(*reduction);
    // The same points one pixel each: a fragment per point that reaches the rasterizer (its centre in the target).
    counter->begin(binned.width, binned.height);
    drawTiles(prepare(count_, layout.splatTargets, binned, static_cast<float>(layout.guard), k, grid, s, farDistance, true));
    result.work.points = counter->end(*reduction);
  }
  // Each point reads one depth texel (and its id, when listed); each fragment tests and writes the depth buffer (and one
  // float channel, packed).
  const std::uint64_t depthTexel = bytesPerTexel(pano.depth.internalFormat());
  const std::uint64_t depthBytes = bytesPerTexel(layout.depthFormat());
  const std::uint64_t channelBytes = packed ? bytesPerTexel(layout.distanceFormat()) / 4 : 0;
  result.work.bytesRead = points * (depthTexel + (split || finite ? sizeof(GLuint) : 0)) + result.work.fragments * depthBytes;
  result.work.bytesWritten = result.work.fragments * (depthBytes + channelBytes);
  return result;
}

}  // namespace sosvr::gles
