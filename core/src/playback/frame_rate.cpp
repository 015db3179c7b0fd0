#include "sosvr/core/playback/frame_rate.hpp"

#include <charconv>

#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

bool parseTerm(std::string_view text, std::int64_t& out) {
  if (text.empty() || text.size() > 7) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size() && out >= 1 && out <= kMaxFrameRateTerm;
}

}  // namespace

FrameRate parseFrameRate(std::string_view text) {
  FrameRate rate;
  const size_t slash = text.find('/');
  const bool ok = slash == std::string_view::npos
                      ? parseTerm(text, rate.numerator)
                      : parseTerm(text.substr(0, slash), rate.numerator) && parseTerm(text.substr(slash + 1), rate.denominator);
  if (!ok)
    throw Error("frame rate '" + std::string(text) + "' is not N or N/D with whole numbers from 1 to 1000000 (e.g. 30 or 30000/1001)");
  return rate;
}

std::string frameRateText(const FrameRate& rate) {
  return rate.denominator == 1 ? std::to_string(rate.numerator) : std::to_string(rate.numerator) + "/" + std::to_string(rate.denominator);
}

}  // namespace sosvr
