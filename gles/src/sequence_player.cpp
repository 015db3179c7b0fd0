#include "sosvr/gles/sequence_player.hpp"

#include <chrono>
#include <cmath>

#include "sosvr/core/error.hpp"

namespace sosvr::gles {

namespace {

ContentClock::Options clockOptions(const SosManifest& manifest, const PlaybackOptions& o) {
  if (!(o.startSeconds >= 0.0) || !std::isfinite(o.startSeconds)) throw Error("the start offset must be 0 s or later");
  ContentClock::Options c;
  c.rate = manifest.sequence->rate;
  c.frames = manifest.sequence->frames;
  c.loop = o.loop;
  c.startNs = std::llround(o.startSeconds * 1e9);
  return c;
}

DatasetSizes sizesOf(const DecodedSosFrame& frame) {
  const DecodedPanorama& p = frame.panoramas[0];
  return {p.color.width, p.color.height, p.depthWidth, p.depthHeight};
}

}  // namespace

SequencePlayer::SequencePlayer(const std::filesystem::path& sequence, const RenderSettings& expected, const PlaybackOptions& options)
    : SequencePlayer(openSequenceSource(sequence, options.decodeThreads), expected, options) {}

SequencePlayer::SequencePlayer(std::unique_ptr<SosFrameSource> source, const RenderSettings& expected, const PlaybackOptions& options)
    : options_(options),
      decoder_(std::make_unique<SequenceDecoder>(std::move(source), SequenceDecoder::Options{options.queue, options.loop})),
      clock_(clockOptions(decoder_->source().manifest(), options)) {
  if (expected.edgeDensity == EdgeDensity::Full)
    throw Error("--edge-density full needs the depth on the CPU, which playback does not keep (use downsampled)");
  // The first frame due decides the sizes; the textures are allocated for them and it is shown first.
  const std::int64_t first = clock_.dueFrame(0);
  decoder_->skipBefore(first);
  std::optional<DecodedSosFrame> frame;
  while (!frame) {
    decoder_->waitFor(first);
    frame = decoder_->takeUpTo(first);
  }
  dataset_ = std::make_unique<GpuSosDataset>(manifest().params, sizesOf(*frame), decoder_->source().depthEncoding(), colorLevelsFor(expected));
  upload_ = std::make_unique<SequenceUpload>(*dataset_);
  uploadFrame(std::move(*frame));
  renderer_ = std::make_unique<SosRenderer>(*dataset_, expected);
}

SequencePlayer::~SequencePlayer() = default;

void SequencePlayer::uploadFrame(DecodedSosFrame&& frame) {
  const auto start = std::chrono::steady_clock::now();
  upload_->upload(frame);
  glFinish();  // the upload's cost, not deferred into the render's
  uploadMs_.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  newestUploaded_ = frame.frame;  // the decoder hands frames over in increasing order
  decoder_->recycle(std::move(frame));
}

void SequencePlayer::takeAndUpload(std::int64_t due) {
  if (std::optional<DecodedSosFrame> frame = decoder_->takeUpTo(due)) uploadFrame(std::move(*frame));
}

PlaybackFrame SequencePlayer::step(std::int64_t displayNs, const std::function<void(SosRenderer&)>& draw) {
  const std::int64_t due = clock_.dueFrame(displayNs);
  lastDisplayNs_ = displayNs;
  lastDue_ = due;
  decoder_->skipBefore(due);  // frames before it can no longer be shown
  PlaybackFrame out;
  const std::int64_t before = newestUploaded_;
  takeAndUpload(due);
  if (!options_.realtime)
    while (newestUploaded_ < due && !decoder_->finished()) {
      decoder_->waitFor(due);
      takeAndUpload(due);
    }
  out.uploaded = newestUploaded_ != before;
  out.paced = pacer_.next(due, newestUploaded_);
  out.index = clock_.indexOf(out.paced.frame);
  const auto start = std::chrono::steady_clock::now();
  draw(*renderer_);
  glFinish();
  renderMs_.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  upload_->frameDrawn();
  return out;
}

bool SequencePlayer::ended(std::int64_t displayNs) const { return clock_.ended(displayNs); }

PlaybackTimes SequencePlayer::times() const { return {decoder_->decodeTimes(), uploadMs_, renderMs_}; }

}  // namespace sosvr::gles
