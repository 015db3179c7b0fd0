// The decode thread and the pacer together, with a source the test controls: frames shown when due, held while the
// decoder is late, skipped (not decoded at all) once they are too late, exact counts; errors after the frames decoded
// before them.
#include <condition_variable>
#include <mutex>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "error_of.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/playback/content_clock.hpp"
#include "sosvr/core/playback/sequence_decoder.hpp"

namespace sosvr {
namespace {

// A source of `frames` frames that blocks inside frame `gate` until released, and can fail at frame `failAt`.
class GatedSource : public SosFrameSource {
 public:
  GatedSource(std::int64_t frames, std::int64_t gate, std::int64_t failAt) : gate_(gate), failAt_(failAt) {
    manifest_.sequence = SequenceInfo{FrameRate{30, 1}, frames, 0};
  }
  const SosManifest& manifest() const override { return manifest_; }
  const DepthEncoding& depthEncoding() const override { return encoding_; }
  void decode(std::int64_t index, DecodedSosFrame& out) override {
    std::unique_lock lock(mutex_);
    calls_.push_back(index);
    if (index == failAt_) throw Error("seq/top_left.mkv: frame " + std::to_string(index) + ": decoding failed");
    if (index == gate_) {
      blocked_ = true;
      changed_.notify_all();
      changed_.wait(lock, [&] { return released_; });
    }
    out.panoramas[0].depth.assign(4, static_cast<std::uint16_t>(index));
  }
  void waitUntilBlocked() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return blocked_; });
  }
  void release() {
    std::lock_guard lock(mutex_);
    released_ = true;
    changed_.notify_all();
  }
  std::vector<std::int64_t> calls() {
    std::lock_guard lock(mutex_);
    return calls_;
  }

 private:
  SosManifest manifest_;
  DepthEncoding encoding_ = DepthEncoding::inverseU16(0.3, INFINITY);
  std::int64_t gate_, failAt_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool blocked_ = false, released_ = false;
  std::vector<std::int64_t> calls_;
};

// One display frame as the player runs it: frames before the due one are not kept from now on, the newest ready
// one up to it is taken, the pacer decides.
PacedFrame displayFrame(SequenceDecoder& decoder, FramePacer& pacer, std::int64_t due, std::int64_t& newest) {
  decoder.skipBefore(due);
  if (auto f = decoder.takeUpTo(due)) {
    newest = f->frame;
    EXPECT_EQ(f->panoramas[0].depth.front(), f->frame % 10);  // the frame's own content
    decoder.recycle(std::move(*f));
  }
  return pacer.next(due, newest);
}

TEST(SequenceDecoder, ALateDecoderHoldsThenSkipsWithExactCounts) {
  // Display and content both at 30 Hz, so display frame i is due frame i. Frame 3's decode blocks through display
  // frames 3-5 (frame 2 held three times); released before display frame 6, the decoder finishes 3, goes straight to
  // 6 without decoding 4 and 5, and 6 is shown: 3, 4, 5 dropped.
  auto owned = std::make_unique<GatedSource>(10, 3, -1);
  GatedSource& source = *owned;
  SequenceDecoder decoder(std::move(owned), {2, false});
  FramePacer pacer;
  std::int64_t newest = -1;
  std::vector<PacedFrame> shown;
  for (std::int64_t i = 0; i < 10; ++i) {
    if (i == 3) source.waitUntilBlocked();
    if (i == 6) {
      decoder.skipBefore(6);  // as the player does: the due frame is known before the decoder is waited for
      source.release();
    }
    if (i < 3 || i >= 6) decoder.waitFor(i);
    shown.push_back(displayFrame(decoder, pacer, i, newest));
  }
  const std::vector<std::int64_t> expected = {0, 1, 2, 2, 2, 2, 6, 7, 8, 9};
  for (size_t i = 0; i < shown.size(); ++i) {
    EXPECT_EQ(shown[i].frame, expected[i]) << "display frame " << i;
    EXPECT_EQ(shown[i].held, i >= 3 && i <= 5) << "display frame " << i;
    EXPECT_EQ(shown[i].dropped, i == 6 ? 3 : 0) << "display frame " << i;
  }
  EXPECT_EQ(pacer.counts().displayFrames, 10);
  EXPECT_EQ(pacer.counts().contentFramesShown, 7);
  EXPECT_EQ(pacer.counts().held, 3);
  EXPECT_EQ(pacer.counts().dropped, 3);
  EXPECT_EQ(source.calls(), (std::vector<std::int64_t>{0, 1, 2, 3, 6, 7, 8, 9}));
  decoder.waitFor(10);  // past the last frame: returns once the decoder has ended
  EXPECT_TRUE(decoder.finished());
}

TEST(SequenceDecoder, LoopingCountsOnAcrossTheEnd) {
  SequenceDecoder decoder(std::make_unique<GatedSource>(10, -1, -1), {3, true});
  FramePacer pacer;
  std::int64_t newest = -1;
  for (std::int64_t i = 0; i < 25; ++i) {
    decoder.waitFor(i);
    EXPECT_EQ(displayFrame(decoder, pacer, i, newest).frame, i);
  }
  EXPECT_EQ(pacer.counts().contentFramesShown, 25);
  EXPECT_FALSE(decoder.finished());
}

TEST(SequenceDecoder, FramesBeforeAnErrorAreShownThenItIsThrown) {
  SequenceDecoder decoder(std::make_unique<GatedSource>(10, -1, 4), {2, false});
  FramePacer pacer;
  std::int64_t newest = -1;
  for (std::int64_t i = 0; i < 4; ++i) {
    decoder.waitFor(i);
    EXPECT_EQ(displayFrame(decoder, pacer, i, newest).frame, i);
  }
  decoder.waitFor(4);
  // Not before frame 4 is due: frame 3 is shown again first.
  EXPECT_EQ(displayFrame(decoder, pacer, 3, newest).frame, 3);
  EXPECT_EQ(test::errorOf([&] { displayFrame(decoder, pacer, 4, newest); }), "seq/top_left.mkv: frame 4: decoding failed");
}

}  // namespace
}  // namespace sosvr
