#include "sosvr/core/metrics/duration_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace sosvr {
namespace {

constexpr double kLowestMs = 1e-6;   // 1 ns
constexpr double kHighestMs = 1e7;   // 2.8 hours
constexpr double kBinRatio = 1.005;  // each bin 0.5% wider than the one before
const double kLogRatio = std::log(kBinRatio);
const int kBins = static_cast<int>(std::ceil(std::log(kHighestMs / kLowestMs) / kLogRatio)) + 1;

int binOf(double ms) { return std::clamp(static_cast<int>(std::floor(std::log(ms / kLowestMs) / kLogRatio)), 0, kBins - 1); }

// The geometric centre of bin b: within half a bin (0.25%) of anything counted in it.
double centreOf(int b) { return kLowestMs * std::exp((b + 0.5) * kLogRatio); }

}  // namespace

DurationHistogram::DurationHistogram() : bins_(static_cast<size_t>(kBins), 0) {}

void DurationHistogram::add(double ms) {
  if (std::isnan(ms)) return;
  ms = std::clamp(ms, kLowestMs, kHighestMs);
  ++bins_[static_cast<size_t>(binOf(ms))];
  min_ = count_ ? std::min(min_, ms) : ms;
  max_ = count_ ? std::max(max_, ms) : ms;
  ++count_;
}

double DurationHistogram::percentileMs(double fraction) const {
  if (count_ == 0) return 0.0;
  const auto rank = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::ceil(fraction * static_cast<double>(count_))), 1, count_);
  if (rank == count_) return max_;
  if (rank == 1) return min_;
  std::int64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<size_t>(b)];
    if (seen >= rank) return std::clamp(centreOf(b), min_, max_);
  }
  return max_;
}

}  // namespace sosvr
