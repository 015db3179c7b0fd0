#pragma once
// A sequence's frame rate as the rational its container stores (30000/1001 for NTSC's 29.97), so that frame times
// are exact: frame k starts at k · denominator / numerator seconds.
#include <cstdint>
#include <string>
#include <string_view>

namespace sosvr {

struct FrameRate {
  std::int64_t numerator = 30;
  std::int64_t denominator = 1;
  double perSecond() const { return static_cast<double>(numerator) / static_cast<double>(denominator); }
  /// When frame `frame` starts, seconds from frame 0.
  double secondsOf(std::int64_t frame) const {
    return static_cast<double>(frame) * static_cast<double>(denominator) / static_cast<double>(numerator);
  }
};

/// The largest numerator and denominator accepted (a million frames per second, or a millionth of one).
inline constexpr std::int64_t kMaxFrameRateTerm = 1'000'000;

/// "30" or "30000/1001": positive whole numbers up to kMaxFrameRateTerm. Throws sosvr::Error naming the text.
FrameRate parseFrameRate(std::string_view text);
/// "30" or "30000/1001" (the form parseFrameRate reads; a denominator of 1 is left out).
std::string frameRateText(const FrameRate& rate);

}  // namespace sosvr
