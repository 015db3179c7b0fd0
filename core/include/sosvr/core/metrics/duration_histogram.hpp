#pragma once
// Timings of a run of any length in fixed memory: durations counted in logarithmic bins 0.5% wide, so a player that
// runs for hours keeps 48 kB per timed quantity instead of 8 bytes a frame. A percentile is the geometric centre of
// the bin the nearest-rank value falls in: within 0.25% of the exact nearest-rank percentile; min and max are exact.
#include <cstdint>
#include <vector>

namespace sosvr {

class DurationHistogram {
 public:
  DurationHistogram();

  /// Adds one duration in milliseconds. Below 1 ns (zero, negative) counts as 1 ns; above 10^7 ms (2.8 h) as that;
  /// NaN is not counted.
  void add(double ms);

  std::int64_t count() const { return count_; }
  bool empty() const { return count_ == 0; }
  double minMs() const { return count_ ? min_ : 0.0; }
  double maxMs() const { return count_ ? max_ : 0.0; }
  /// The nearest-rank percentile (fraction in (0, 1]), 0 when empty; fraction 1 is the exact maximum.
  double percentileMs(double fraction) const;

 private:
  std::vector<std::int64_t> bins_;
  std::int64_t count_ = 0;
  double min_ = 0.0, max_ = 0.0;
};

}  // namespace sosvr
