// The two sources of a sequence's frames: eight video streams, or each frame's eight image files.
#include <optional>

#include "sosvr/core/data/frame_pattern.hpp"
#include "sosvr/core/data/image_io.hpp"
#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/srgb.hpp"
#include "sosvr/core/playback/sequence_decoder.hpp"
#include "sosvr/core/render/parallel_rows.hpp"
#include "sosvr/core/video/video_reader.hpp"

namespace sosvr {

namespace fs = std::filesystem;

namespace {

// Tiles of the depth the codes decode to (what the GPU holds).
void buildTilesOf(DecodedPanorama& p, const DepthEncoding& encoding) {
  DepthImage depth(p.depthWidth, p.depthHeight);
  for (size_t i = 0; i < p.depth.size(); ++i) depth.values[i] = decodeInverseU16(p.depth[i], encoding);
  p.tiles = buildTileGrids(depth);
}

// Frames as image files: each frame is read as a still is, then converted to the GPU's codes. Frame 0, read to
// learn the sizes and the depth encoding, is kept for its first decode.
class ImageSequenceSource : public SosFrameSource {
 public:
  explicit ImageSequenceSource(const fs::path& folder) : folder_(folder), first_(readSosDataset(folder, nullptr, 0)) {
    manifest_ = first_->manifest;
    sizes_ = first_->sizes();
    encoding_ = sequenceDepthEncoding(*first_);
  }
  const SosManifest& manifest() const override { return manifest_; }
  const DepthEncoding& depthEncoding() const override { return encoding_; }

  void decode(std::int64_t index, DecodedSosFrame& out) override {
    SosDataset frame;
    if (index == 0 && first_) frame = std::move(*first_);
    else frame = readSosDataset(folder_, nullptr, index);
    first_.reset();
    requireSequenceSizes(frame, sizes_, folder_);
    parallelRows(4, 0, [&](int k) {
      const PanoramaImages& src = frame.panoramas[static_cast<size_t>(k)];
      DecodedPanorama& p = out.panoramas[static_cast<size_t>(k)];
      p.color.width = src.color.width;
      p.color.height = src.color.height;
      p.color.pixels = VideoPixels::Rgba8;
      p.color.planes[0].resize(static_cast<size_t>(src.color.width) * src.color.height * 4);
      for (size_t i = 0, n = static_cast<size_t>(src.color.width) * src.color.height; i < n; ++i) {
        for (size_t c = 0; c < 3; ++c) p.color.planes[0][4 * i + c] = linearToSrgb8(src.color.rgb[3 * i + c]);
        p.color.planes[0][4 * i + 3] = 255;
      }
      p.depthWidth = src.depth.width;
      p.depthHeight = src.depth.height;
      p.depth.resize(src.depth.values.size());
      for (size_t i = 0; i < p.depth.size(); ++i) p.depth[i] = encodeInverseU16(src.depth.values[i], encoding_);
      buildTilesOf(p, encoding_);
    });
  }

 private:
  fs::path folder_;
  std::optional<SosDataset> first_;
  SosManifest manifest_;
  DatasetSizes sizes_;
  DepthEncoding encoding_;
};

// Frames from eight video streams, decoded in parallel (`threads` at a time; 0: as many as the machine's cores).
class VideoSequenceSource : public SosFrameSource {
 public:
  VideoSequenceSource(const fs::path& folder, SosManifest manifest, int threads) : manifest_(std::move(manifest)), threads_(threads) {
    const std::int64_t frames = manifest_.sequence->frames;
    readers_.reserve(8);
    for (size_t i = 0; i < 8; ++i) {
      const PanoramaFiles& files = manifest_.panoramas[i / 2];
      VideoReader& r = readers_.emplace_back(folder / (i % 2 == 0 ? files.color : files.depth));
      const VideoStreamInfo& info = r.info();
      requireSequenceStream(r, i % 2 == 0 ? VideoPixels::Yuv420p8 : VideoPixels::Gray16, frames);
      const VideoStreamInfo& first = readers_[i % 2].info();
      if (info.width != first.width || info.height != first.height)
        throw Error(r.path().string() + ": the stream is " + std::to_string(info.width) + "x" + std::to_string(info.height) + " but " +
                    readers_[i % 2].path().filename().string() + " is " + std::to_string(first.width) + "x" + std::to_string(first.height) +
                    " (all four panoramas share one size)");
    }
    const DatasetSizes sizes{readers_[0].info().width, readers_[0].info().height, readers_[1].info().width, readers_[1].info().height};
    if (!sizes.integerFactorApart())
      throw Error(readers_[1].path().string() + ": depth " + std::to_string(sizes.depthWidth) + "x" + std::to_string(sizes.depthHeight) +
                  " and colour " + std::to_string(sizes.colorWidth) + "x" + std::to_string(sizes.colorHeight) + " are not one integer factor apart");
    next_.fill(0);
  }
  const SosManifest& manifest() const override { return manifest_; }
  const DepthEncoding& depthEncoding() const override { return manifest_.depthEncoding; }

  void decode(std::int64_t index, DecodedSosFrame& out) override {
    std::array<std::exception_ptr, 8> failures;
    parallelRows(8, threads_, [&](int s) {
      try {
        decodeStream(static_cast<size_t>(s), index, out);
      } catch (...) {
        failures[static_cast<size_t>(s)] = std::current_exception();
      }
    });
    for (const auto& f : failures)
      if (f) std::rethrow_exception(f);
  }

 private:
  void decodeStream(size_t s, std::int64_t index, DecodedSosFrame& out) {
    VideoReader& r = readers_[s];
    if (next_[s] != index) r.seek(index);
    DecodedPanorama& p = out.panoramas[s / 2];
    VideoFrame& target = s % 2 == 0 ? p.color : scratch_[s / 2];
    if (!r.read(target))
      throw Error(r.path().string() + ": frame " + std::to_string(index) + ": the stream ends after " + std::to_string(index) +
                  " frames (the sequence has " + std::to_string(manifest_.sequence->frames) + ")");
    next_[s] = index + 1;
    if (s % 2 == 0) return;
    p.depthWidth = target.width;
    p.depthHeight = target.height;
    p.depth.swap(target.gray);
    buildTilesOf(p, manifest_.depthEncoding);
  }

  SosManifest manifest_;
  int threads_ = 0;
  std::vector<VideoReader> readers_;
  std::array<std::int64_t, 8> next_{};
  std::array<VideoFrame, 4> scratch_;  // depth as decoded, before its codes move into the frame
};

}  // namespace

std::unique_ptr<SosFrameSource> openSequenceSource(const fs::path& folder, int decodeThreads) {
  if (decodeThreads < 0 || decodeThreads > 64) throw Error("decode threads " + std::to_string(decodeThreads) + " is not 0 (one per core) to 64");
  const fs::path manifestPath = folder / "sos.json";
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(folder.string() + ": dataset folder not found");
  SosManifest manifest = parseSosManifest(readFileBytes(manifestPath), manifestPath.string());
  if (!manifest.sequence) throw Error(manifestPath.string() + ": a still dataset (no \"sequence\"): nothing to play");
  int videos = 0;
  for (const PanoramaFiles& f : manifest.panoramas) videos += isVideoStreamName(f.color) + isVideoStreamName(f.depth);
  if (videos == 8) return std::make_unique<VideoSequenceSource>(folder, std::move(manifest), decodeThreads);
  if (videos == 0) return std::make_unique<ImageSequenceSource>(folder);
  throw Error(manifestPath.string() + ": " + std::to_string(videos) +
              " of the eight files are video streams and the rest image patterns; playback reads one kind (sosvr encode makes all eight video)");
}

}  // namespace sosvr
