#include "sosvr/gles/gpu_dataset.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <span>
#include <cmath>
#include <limits>

#include "sosvr/core/geometry/panorama_pyramid.hpp"
#include "sosvr/core/render/parallel_rows.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/gles/gl_error.hpp"

namespace sosvr::gles {

const TileGrid& GpuPanorama::tilesFor(int factor) const {
  for (const auto& t : tiles)
    if (t.factor == factor) return t;
  return tiles[0];
}

namespace {

// A GL_SRGB8 texel's 3 bytes are stored as 4 (RGBX): measured on llvmpipe and softpipe (the TextureMemory test holds
// memoryBytes() to what the driver keeps), and GPUs commonly pad 24-bit texels the same way.
constexpr std::size_t kStoredSrgb8Bytes = 4;

std::size_t storedSrgb8Bytes(const std::vector<std::uint8_t>& rgbCodes) { return rgbCodes.size() / 3 * kStoredSrgb8Bytes; }

// The ids, tile by tile, of the grid's samples that `keep` accepts.
SampleList listSamples(const TileGrid& grid, const std::function<bool(int j, int i)>& keep) {
  SampleList out;
  std::vector<std::uint32_t> ids;
  out.tileStart.reserve(grid.tiles.size() + 1);
  for (int ty = 0; ty < grid.tilesY; ++ty)
    for (int tx = 0; tx < grid.tilesX; ++tx) {
      out.tileStart.push_back(static_cast<std::uint32_t>(ids.size()));
      const auto tile = static_cast<std::uint32_t>(ty * grid.tilesX + tx);
      for (int a = 0; a < kTileSize; ++a)
        for (int b = 0; b < kTileSize; ++b) {
          const int j = tx * kTileSize + b, i = ty * kTileSize + a;
          if (j < grid.samplesX && i < grid.samplesY && keep(j, i))
            ids.push_back(tile * kTileSize * kTileSize + static_cast<std::uint32_t>(a * kTileSize + b));
        }
    }
  out.tileStart.push_back(static_cast<std::uint32_t>(ids.size()));
  out.ids = Buffer();
  out.ids.setData(GL_ELEMENT_ARRAY_BUFFER, std::as_bytes(std::span(ids)));
  out.ids.setLabel("sos splat samples");
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  return out;
}

}  // namespace

const GpuDepthEdges& GpuSosDataset::depthEdges(int k, int factor) const {
  if (streamed_) throw Error("edge density full needs a dataset's depth on the CPU; a played sequence does not keep it (use --edge-density downsampled)");
  const auto slot = std::find(kDepthFactors.begin() + 1, kDepthFactors.end(), factor);
  if (slot == kDepthFactors.end()) throw Error("depth edges: no downsampling factor " + std::to_string(factor));
  GpuDepthEdges& out = edges_[static_cast<size_t>(k)][static_cast<size_t>(slot - kDepthFactors.begin() - 1)];
  if (out.downsampled.ids) return out;
  const DepthImage& depth = quantized_.panoramas[static_cast<size_t>(k)].depth;
  const DepthEdges edges = sosvr::depthEdges(depth, factor);
  const GpuPanorama& pano = panoramas_[static_cast<size_t>(k)];
  takeGlErrors();
  out.downsampled = listSamples(pano.tilesFor(factor), [&](int j, int i) {
    return !edges.at(j, i) && std::isfinite(depth.at(splatTexel(j, factor, depth.width), splatTexel(i, factor, depth.height)));
  });
  out.full = listSamples(pano.tilesFor(1), [&](int x, int y) { return edges.at(x / factor, y / factor) && std::isfinite(depth.at(x, y)); });
  memoryBytes_ += 4 * (out.downsampled.tileStart.back() + out.full.tileStart.back());
  const std::string errors = takeGlErrors();
  if (!errors.empty()) throw GlError("uploading the splat's sample lists failed: " + errors);
  return out;
}

const SampleList* GpuSosDataset::finiteSamples(int k, int factor) const {
  if (streamed_) return nullptr;
  const auto slot = std::find(kDepthFactors.begin(), kDepthFactors.end(), factor);
  if (slot == kDepthFactors.end()) throw Error("finite samples: no downsampling factor " + std::to_string(factor));
  std::optional<SampleList>& out = finite_[static_cast<size_t>(k)][static_cast<size_t>(slot - kDepthFactors.begin())];
  if (out) return out->ids ? &*out : nullptr;
  const DepthImage& depth = quantized_.panoramas[static_cast<size_t>(k)].depth;
  const GpuPanorama& pano = panoramas_[static_cast<size_t>(k)];
  const TileGrid& grid = pano.tilesFor(factor);
  const auto finite = [&](int j, int i) { return std::isfinite(depth.at(splatTexel(j, factor, depth.width), splatTexel(i, factor, depth.height))); };
  // Worth listing only where a drawn tile (one with a finite sample) also holds infinite ones.
  std::size_t drawnIds = 0, finiteIds = 0;
  for (int ty = 0; ty < grid.tilesY; ++ty)
    for (int tx = 0; tx < grid.tilesX; ++tx) {
      if (!std::isfinite(grid.tiles[static_cast<size_t>(ty * grid.tilesX + tx)].nearest)) continue;
      drawnIds += kTileSize * kTileSize;
      for (int a = 0; a < kTileSize; ++a)
        for (int b = 0; b < kTileSize; ++b) {
          const int j = tx * kTileSize + b, i = ty * kTileSize + a;
          if (j < grid.samplesX && i < grid.samplesY && finite(j, i)) ++finiteIds;
        }
    }
  if (finiteIds * 10 > drawnIds * 9) {
    out = SampleList{};
    return nullptr;
  }
  takeGlErrors();
  out = listSamples(grid, finite);
  memoryBytes_ += 4 * out->tileStart.back();
  const std::string errors = takeGlErrors();
  if (!errors.empty()) throw GlError("uploading the splat's sample lists failed: " + errors);
  return &*out;
}

ColorLevels colorLevelsFor(const RenderSettings& settings) {
  return settings.footprint == Footprint::Off ? ColorLevels::Base : ColorLevels::MipChain;
}

const SosDataset& GpuSosDataset::quantizedReference() const {
  if (!keepsReference_) throw Error("GpuSosDataset: built without its CPU reference (construct it with CpuReference::Keep)");
  return quantized_;
}

GpuSosDataset::GpuSosDataset(const SosTexels& texels, GpuDepthFormat depthFormat, ColorLevels colorLevels, CpuReference reference)
    : params_(texels.manifest.params), depthFormat_(depthFormat), colorLevels_(colorLevels),
      keepsReference_(reference == CpuReference::Keep) {
  const auto start = std::chrono::steady_clock::now();
  quantized_.manifest = texels.manifest;
  takeGlErrors();
  // 16-bit inverse depth over [nearest finite depth, ∞): the step in 1/d is uniform, so the parallax error a code
  // step causes is the same at every distance.
  float nearest = std::numeric_limits<float>::infinity();
  for (const auto& p : texels.panoramas)
    for (float d : p.depth.values) nearest = std::min(nearest, d);
  const DepthEncoding encoding = DepthEncoding::inverseU16(std::isfinite(nearest) ? nearest * 0.999 : 1.0, INFINITY);
  inverseScale_ = 1.0 / encoding.near / 65535.0;
  inverseOffset_ = 0.0;

  // What the textures hold, converted on parallel threads (a panorama each), then uploaded from this thread (GL's).
  // Three bytes per colour texel (GL_SRGB8), the texels' codes as they are: the sampler decodes to linear, and a
  // 4096×2048 SOS fits the memory budget. quantized_ keeps the same values as CPU images (u16-quantized depth; the
  // codes' linear colour when asked). The chain averages the base in linear light, so it needs the floats either way.
  const bool inverse = depthFormat == GpuDepthFormat::InverseU16;
  // What each code decodes to on the GPU, once per code rather than once per texel.
  std::vector<float> decoded(inverse ? 65536 : 0);
  for (size_t c = 0; c < decoded.size(); ++c)
    decoded[c] = c == 0 ? INFINITY : static_cast<float>(1.0 / (static_cast<double>(c) * inverseScale_ + inverseOffset_));
  std::array<std::vector<std::vector<std::uint8_t>>, 4> coarser;  // levels 1 … N, sRGB codes
  std::array<std::vector<std::uint16_t>, 4> codes;
  parallelRows(4, 0, [&](int row) {
    const auto k = static_cast<size_t>(row);
    const PanoramaTexels& src = texels.panoramas[k];
    PanoramaImages& quantized = quantized_.panoramas[k];
    quantized.depth = inverse ? DepthImage(src.depth.width, src.depth.height) : src.depth;
    const bool needsFloats = keepsReference_ || colorLevels == ColorLevels::MipChain;
    ColorImage base = needsFloats ? decodeSrgb8(src.color) : ColorImage();
    if (colorLevels == ColorLevels::MipChain)
      for (const ColorImage& level : coarserLevels(base)) coarser[k].push_back(encodeSrgb8(level).codes);
    if (keepsReference_) quantized.color = std::move(base);
    if (inverse) {
      codes[k].resize(src.depth.values.size());
      encodeInverseU16(src.depth.values, encoding, codes[k]);
      for (size_t i = 0; i < codes[k].size(); ++i) quantized.depth.values[i] = decoded[codes[k][i]];
    }
    panoramas_[k].tiles = buildTileGrids(quantized.depth);
  });
  const auto converted = std::chrono::steady_clock::now();
  for (size_t k = 0; k < 4; ++k) {
    const PanoramaTexels& src = texels.panoramas[k];
    GpuPanorama& gpu = panoramas_[k];
    gpu.color = Texture2D();
    gpu.color.allocate(GL_SRGB8, src.color.width, src.color.height, 1 + static_cast<int>(coarser[k].size()))
        .setImage(0, GL_RGB, GL_UNSIGNED_BYTE, src.color.codes.data())
        .setFilter(GL_NEAREST, GL_NEAREST)
        .setLabel("sos colour");
    memoryBytes_ += storedSrgb8Bytes(src.color.codes);
    for (size_t level = 0; level < coarser[k].size(); ++level) {
      gpu.color.setImage(static_cast<int>(level) + 1, GL_RGB, GL_UNSIGNED_BYTE, coarser[k][level].data());
      memoryBytes_ += storedSrgb8Bytes(coarser[k][level]);
    }
    // texelFetch ignores the sampler; the footprint lookup's textureLod filters trilinearly, wrapping the azimuth
    // seam and clamping at the poles.
    if (!coarser[k].empty()) gpu.color.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).setWrap(GL_REPEAT, GL_CLAMP_TO_EDGE);
    gpu.depth = Texture2D();
    if (inverse) {
      gpu.depth.allocate(GL_R16UI, src.depth.width, src.depth.height).setImage(0, GL_RED_INTEGER, GL_UNSIGNED_SHORT, codes[k].data());
      memoryBytes_ += codes[k].size() * 2;
    } else {
      gpu.depth.allocate(GL_R32F, src.depth.width, src.depth.height).setImage(0, GL_RED, GL_FLOAT, src.depth.values.data());
      memoryBytes_ += src.depth.values.size() * 4;
    }
    gpu.depth.setFilter(GL_NEAREST, GL_NEAREST).setLabel("sos depth");
  }
  glFinish();  // the upload's time is the driver's copy, not a deferred one
  times_.convertMs = std::chrono::duration<double, std::milli>(converted - start).count();
  times_.uploadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - converted).count();
  const std::string errors = takeGlErrors();
  if (!errors.empty()) throw GlError("uploading the SOS dataset to the GPU failed: " + errors);
}

GpuSosDataset::GpuSosDataset(const SosParams& params, const DatasetSizes& sizes, const DepthEncoding& encoding, ColorLevels colorLevels)
    : params_(params), streamed_(true), sizes_(sizes), depthFormat_(GpuDepthFormat::InverseU16), colorLevels_(colorLevels) {
  // inverse_u16: 1/d = v/65535 · (1/near − 1/far) + 1/far.
  const double inverseFar = std::isinf(encoding.far) ? 0.0 : 1.0 / encoding.far;
  inverseScale_ = (1.0 / encoding.near - inverseFar) / 65535.0;
  inverseOffset_ = inverseFar;
  quantized_.manifest.params = params;
  takeGlErrors();
  panoramas_ = makeStreamedPanoramas();
  const std::size_t colorTexels = static_cast<std::size_t>(sizes.colorWidth) * sizes.colorHeight;
  memoryBytes_ = 2 * 4 * (colorTexels * 4 * (colorLevels == ColorLevels::MipChain ? 4 : 3) / 3 +
                          static_cast<std::size_t>(sizes.depthWidth) * sizes.depthHeight * 2);  // both sets
  const std::string errors = takeGlErrors();
  if (!errors.empty()) throw GlError("allocating the sequence's textures failed: " + errors);
}

std::array<GpuPanorama, 4> GpuSosDataset::makeStreamedPanoramas() const {
  std::array<GpuPanorama, 4> out;
  int levels = 1;
  if (colorLevels_ == ColorLevels::MipChain)
    for (int size = std::max(sizes_.colorWidth, sizes_.colorHeight); size > 1; size /= 2) ++levels;
  for (GpuPanorama& p : out) {
    p.color = Texture2D();
    p.color.allocate(GL_SRGB8_ALPHA8, sizes_.colorWidth, sizes_.colorHeight, levels).setFilter(GL_NEAREST, GL_NEAREST).setLabel("sos colour");
    if (levels > 1) p.color.setFilter(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR).setWrap(GL_REPEAT, GL_CLAMP_TO_EDGE);
    p.depth = Texture2D();
    p.depth.allocate(GL_R16UI, sizes_.depthWidth, sizes_.depthHeight).setFilter(GL_NEAREST, GL_NEAREST).setLabel("sos depth");
  }
  return out;
}

}  // namespace sosvr::gles
