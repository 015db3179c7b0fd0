#include "sosvr/core/playback/sequence_decoder.hpp"

#include <chrono>

#include "sosvr/core/error.hpp"

namespace sosvr {

SequenceDecoder::SequenceDecoder(std::unique_ptr<SosFrameSource> source, const Options& options)
    : source_(std::move(source)), options_(options) {
  if (!source_->manifest().sequence) throw Error("the dataset is a still, not a sequence");
  frames_ = source_->manifest().sequence->frames;
  if (options_.capacity < 1) options_.capacity = 1;
  thread_ = std::thread([this] { run(); });
}

SequenceDecoder::~SequenceDecoder() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void SequenceDecoder::run() {
  for (;;) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return stop_ || (static_cast<int>(queue_.size()) < options_.capacity && !ended_ && !failure_); });
    if (stop_) return;
    // Behind the display: go straight to the first frame that can still be shown (the source seeks; a video stream
    // decodes from the key frame before it) instead of decoding every late frame in turn, which a decoder slower
    // than the content would never catch up with.
    if (next_ < skipBefore_) next_ = skipBefore_;
    const std::int64_t counted = next_;
    if (!options_.loop && counted >= frames_) {
      ended_ = true;
      changed_.notify_all();
      continue;
    }
    DecodedSosFrame buffer;
    if (!spare_.empty()) {
      buffer = std::move(spare_.back());
      spare_.pop_back();
    }
    lock.unlock();
    const auto start = std::chrono::steady_clock::now();
    try {
      source_->decode(counted % frames_, buffer);
    } catch (...) {
      lock.lock();
      failure_ = std::current_exception();
      failedAt_ = counted;
      changed_.notify_all();
      return;
    }
    buffer.frame = counted;
    buffer.decodeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    lock.lock();
    ++next_;
    decodeTimes_.add(buffer.decodeMs);
    queue_.push_back(std::move(buffer));
    changed_.notify_all();
  }
}

std::optional<DecodedSosFrame> SequenceDecoder::takeUpTo(std::int64_t due) {
  std::unique_lock lock(mutex_);
  std::optional<DecodedSosFrame> newest;
  while (!queue_.empty() && queue_.front().frame <= due) {
    if (newest) spare_.push_back(std::move(*newest));
    newest = std::move(queue_.front());
    queue_.pop_front();
  }
  if (!newest && queue_.empty() && failure_ && due >= failedAt_) std::rethrow_exception(failure_);
  changed_.notify_all();
  return newest;
}

void SequenceDecoder::recycle(DecodedSosFrame&& frame) {
  std::lock_guard lock(mutex_);
  if (static_cast<int>(spare_.size()) < options_.capacity + 1) spare_.push_back(std::move(frame));
}

void SequenceDecoder::skipBefore(std::int64_t frame) {
  std::lock_guard lock(mutex_);
  skipBefore_ = std::max(skipBefore_, frame);
}

void SequenceDecoder::waitFor(std::int64_t frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] {
    return (!queue_.empty() && queue_.back().frame >= frame) || static_cast<int>(queue_.size()) >= options_.capacity || ended_ ||
           failure_ || (next_ > frame && queue_.empty());
  });
}

bool SequenceDecoder::finished() {
  std::lock_guard lock(mutex_);
  return ended_ && queue_.empty();
}

DurationHistogram SequenceDecoder::decodeTimes() {
  std::lock_guard lock(mutex_);
  return decodeTimes_;
}

}  // namespace sosvr
