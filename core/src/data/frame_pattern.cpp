#include "sosvr/core/data/frame_pattern.hpp"

#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

// Walks the pattern: literal text to `literal`, each placeholder's width (0 for "%d") to `placeholder`.
template <typename Literal, typename Placeholder>
void walk(std::string_view pattern, Literal literal, Placeholder placeholder) {
  auto refuse = [&](const std::string& why) { throw Error("frame pattern '" + std::string(pattern) + "' " + why); };
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      literal(pattern[i]);
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      literal('%');
      ++i;
    } else if (i + 1 < pattern.size() && pattern[i + 1] == 'd') {
      placeholder(0);
      ++i;
    } else if (i + 3 < pattern.size() && pattern[i + 1] == '0' && pattern[i + 2] >= '1' && pattern[i + 2] <= '9' && pattern[i + 3] == 'd') {
      placeholder(pattern[i + 2] - '0');
      i += 3;
    } else {
      refuse("has a '%' that is not %d, %0Nd (N from 1 to 9) or %%");
    }
  }
}

}  // namespace

void validateFramePattern(std::string_view pattern) {
  int placeholders = 0;
  const auto ignore = [](char) {};
  const auto count = [&](int) { ++placeholders; };
  walk(pattern, ignore, count);
  if (placeholders != 1)
    throw Error("frame pattern '" + std::string(pattern) + "' needs exactly one frame number (%d or %0Nd, e.g. top_left_%05d.png), not " +
                std::to_string(placeholders));
}

bool isVideoStreamName(std::string_view name) { return name.find('%') == std::string_view::npos; }

std::string framePatternName(std::string_view pattern, std::int64_t number) {
  validateFramePattern(pattern);
  if (number < 0) throw Error("frame pattern '" + std::string(pattern) + "': frame number " + std::to_string(number) + " is negative");
  std::string out;
  const auto copy = [&](char c) { out += c; };
  const auto padded = [&](int width) {
    const std::string digits = std::to_string(number);
    if (static_cast<int>(digits.size()) < width) out.append(static_cast<size_t>(width) - digits.size(), '0');
    out += digits;
  };
  walk(pattern, copy, padded);
  return out;
}

}  // namespace sosvr
