// The content clock and the frame pacer: frame rates as rationals, the frame due at every display time exact across
// boundaries, loops, pauses and a start offset, and what a late decoder makes the player hold and drop, counted.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "sosvr/core/error.hpp"
#include "sosvr/core/playback/content_clock.hpp"

namespace sosvr {
namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

// Display frame n of a `hz` display, in nanoseconds: the first nanosecond at or after n / hz seconds.
std::int64_t displayTime(std::int64_t n, std::int64_t hz) { return (n * kSecond + hz - 1) / hz; }

TEST(FrameRate, ParsesWholeNumbersAndRationalsAndNamesWhatItRejects) {
  EXPECT_EQ(parseFrameRate("30").numerator, 30);
  EXPECT_EQ(parseFrameRate("30").denominator, 1);
  const FrameRate ntsc = parseFrameRate("30000/1001");
  EXPECT_EQ(ntsc.numerator, 30000);
  EXPECT_EQ(ntsc.denominator, 1001);
  EXPECT_NEAR(ntsc.perSecond(), 29.97003, 1e-5);
  EXPECT_EQ(frameRateText(ntsc), "30000/1001");
  EXPECT_EQ(frameRateText(parseFrameRate("90")), "90");
  for (const char* bad : {"", "0", "-30", "29.97", "30/0", "30/", "/1001", "1/2/3", "1000001", "30 ", "abc", "1e3"}) {
    try {
      parseFrameRate(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + std::string(bad) + "'"), std::string::npos) << e.what();
    }
  }
}

TEST(ContentClock, TheDueFrameIsExactAtEveryBoundary) {
  const ContentClock clock({parseFrameRate("30000/1001"), 1'000'000, true, 0});
  for (std::int64_t k = 0; k < 200'000; k += 7) {
    // Frame k starts at k · 1001 / 30000 s: the nanosecond at or after it shows k, the one before k − 1.
    const std::int64_t start = (k * 1001 * kSecond + 29'999) / 30'000;
    EXPECT_EQ(clock.dueFrame(start), k);
    if (k > 0) {
      EXPECT_EQ(clock.dueFrame(start - 1), k - 1);
    }
  }
  // Ten hours in, still exact.
  const std::int64_t tenHours = 36'000 * kSecond;
  EXPECT_EQ(clock.dueFrame(tenHours), 1'078'921);  // 36000 · 30000 / 1001 = 1078921.08
}

TEST(ContentClock, ThirtyFramesAtNinetyHertzEachShowThreeTimes) {
  const ContentClock clock({parseFrameRate("30"), 300, true, 0});
  FramePacer pacer;
  for (std::int64_t n = 0; n < 90 * 60; ++n) {  // a minute
    const std::int64_t due = clock.dueFrame(displayTime(n, 90));
    ASSERT_EQ(due, n / 3) << n;
    const PacedFrame shown = pacer.next(due, due + 2);  // a decoder two frames ahead
    EXPECT_EQ(shown.frame, n / 3);
    EXPECT_FALSE(shown.held);
    EXPECT_EQ(shown.dropped, 0);
    EXPECT_EQ(clock.indexOf(shown.frame), n / 3 % 300);  // six loops of the 300 frames
  }
  EXPECT_EQ(pacer.counts().displayFrames, 5400);
  EXPECT_EQ(pacer.counts().contentFramesShown, 1800);
  EXPECT_EQ(pacer.counts().held, 0);
  EXPECT_EQ(pacer.counts().dropped, 0);
}

TEST(ContentClock, LoopsOrHoldsTheLastFrame) {
  const ContentClock looping({parseFrameRate("30"), 10, true, 0});
  const ContentClock once({parseFrameRate("30"), 10, false, 0});
  const std::int64_t end = (10 * kSecond + 29) / 30;  // the eleventh frame's start
  EXPECT_EQ(looping.dueFrame(end - 1), 9);
  EXPECT_EQ(looping.dueFrame(end), 10);
  EXPECT_EQ(looping.indexOf(looping.dueFrame(end)), 0);
  EXPECT_EQ(looping.indexOf(looping.dueFrame(5 * end + 1)), 0);
  EXPECT_FALSE(looping.ended(100 * kSecond));
  EXPECT_EQ(once.dueFrame(end - 1), 9);
  EXPECT_FALSE(once.ended(end - 1));
  EXPECT_EQ(once.dueFrame(end), 9);
  EXPECT_EQ(once.dueFrame(100 * kSecond), 9);
  EXPECT_TRUE(once.ended(end));
}

TEST(ContentClock, PauseStopsContentTimeAndAStartOffsetShiftsIt) {
  ContentClock clock({parseFrameRate("30"), 1000, true, 2 * kSecond});
  EXPECT_EQ(clock.dueFrame(0), 60);  // two seconds in
  FramePacer pacer;
  EXPECT_EQ(pacer.next(clock.dueFrame(0), 60).dropped, 0) << "the frames before the start are not owed";
  clock.pause(kSecond / 2);
  clock.pause(kSecond);  // twice: the first pause holds
  EXPECT_TRUE(clock.paused());
  EXPECT_EQ(clock.dueFrame(kSecond + kSecond / 2), 75);  // frozen at 2.5 s of content
  EXPECT_EQ(clock.contentNs(10 * kSecond), 2 * kSecond + kSecond / 2);
  for (int i = 0; i < 5; ++i) {
    const PacedFrame shown = pacer.next(clock.dueFrame(kSecond + i), 200);
    EXPECT_FALSE(shown.held) << "a paused frame repeats; it is not late";
  }
  clock.resume(3 * kSecond / 2);  // paused for a second
  clock.resume(2 * kSecond);      // running: nothing changes
  EXPECT_FALSE(clock.paused());
  EXPECT_EQ(clock.dueFrame(2 * kSecond), 90);  // 2 s of display, 1 s of it paused: 3 s of content
  EXPECT_EQ(clock.contentNs(3 * kSecond), 4 * kSecond);
  EXPECT_THROW(ContentClock({parseFrameRate("30"), 0, true, 0}), Error);
  EXPECT_THROW(ContentClock({parseFrameRate("30"), 10, true, -1}), Error);
}

// A decoder that takes 100 ms over frame 3 (a test decoder that sleeps) and is instant otherwise, decoding in order:
// frames 3 to 6 are all ready at 0.2 s. At 90 Hz the nine display frames from 0.1 s (frame 3's time) to 0.2 s hold
// frame 2, then frame 6 is shown and 3, 4 and 5 are dropped.
TEST(FramePacer, ALateDecoderHoldsThenSkipsWithExactCounts) {
  const ContentClock clock({parseFrameRate("30"), 30, true, 0});
  auto readyAt = [](std::int64_t frame) {
    return frame < 3 ? frame * kSecond / 30 : std::max<std::int64_t>(frame * kSecond / 30, kSecond / 5);
  };
  FramePacer pacer;
  int heldFrames = 0;
  for (std::int64_t n = 0; n < 90; ++n) {
    const std::int64_t t = displayTime(n, 90);
    std::int64_t newest = -1;
    while (newest + 1 < 1000 && readyAt(newest + 1) <= t) ++newest;
    const PacedFrame shown = pacer.next(clock.dueFrame(t), newest);
    if (n >= 9 && n < 18) {
      EXPECT_EQ(shown.frame, 2) << n;
      EXPECT_TRUE(shown.held) << n;
      ++heldFrames;
    } else {
      EXPECT_EQ(shown.frame, n / 3) << n;
      EXPECT_FALSE(shown.held) << n;
    }
    EXPECT_EQ(shown.dropped, n == 18 ? 3 : 0) << n;
  }
  EXPECT_EQ(heldFrames, 9);
  EXPECT_EQ(pacer.counts().displayFrames, 90);
  EXPECT_EQ(pacer.counts().contentFramesShown, 27);
  EXPECT_EQ(pacer.counts().held, 9);
  EXPECT_EQ(pacer.counts().dropped, 3);
}

}  // namespace
}  // namespace sosvr
