#pragma once
// Statistics over evaluated viewpoints (sosvr eval) and the Pareto front of speed/accuracy runs (sosvr bench).
#include <vector>

namespace sosvr {

/// One evaluated eye view.
struct ViewQuality {
  double psnr = 0.0;          ///< dB, sRGB display values
  double ssim = 0.0;
  double holeFraction = 0.0;  ///< of pixels, before hole filling
  /// Geometry: the merged distance against the true one, over non-hole pixels where both are finite.
  double distanceErrorMedian = 0.0;  ///< median relative error |d − d_true| / d_true
  double distanceErrorP90 = 0.0;     ///< its 90th percentile (silhouettes live here)
  double farFieldMismatch = 0.0;     ///< fraction of non-hole pixels where exactly one of the two is infinite
  double ivpsnr = 0.0;               ///< IV-PSNR (dB) on BT.709 Y'CbCr of the sRGB codes (view_metrics.hpp)
  double edgePsnr = 0.0;             ///< PSNR over the pixels within 2 px of a depth discontinuity; NaN when none
  double interiorPsnr = 0.0;         ///< PSNR over the rest; NaN when none
};

/// Per scene or overall; the JSON keys of `sosvr eval`.
struct QualitySummary {
  double psnrMean = 0.0, psnrMedian = 0.0, psnrP5 = 0.0;
  double ssimMean = 0.0;
  double holeFractionMean = 0.0, holeFractionMax = 0.0;
  double distanceErrorMedian = 0.0;  ///< median over views of each view's median relative distance error
  double distanceErrorP90 = 0.0;     ///< median over views of each view's 90th percentile
  double farFieldMismatchMean = 0.0;
  double ivpsnrMean = 0.0;
  double edgePsnrMean = 0.0, interiorPsnrMean = 0.0;  ///< over the views that have such pixels
  int viewpoints = 0;
};

/// Mean, median and 5th percentile (nearest rank) of PSNR, mean SSIM, mean and max hole fraction, the median over
/// views of the distance errors and the mean far-field mismatch. Infinite PSNR
/// (a perfect view) is capped at 100 dB so that one perfect view does not make the mean infinite.
QualitySummary summarize(const std::vector<ViewQuality>& views);

/// The median (the mean of the two middle values for an even count); 0 for no values.
double median(std::vector<double> values);

/// The nearest-rank percentile: the smallest value with at least `fraction` of the values at or below it
/// (fraction in (0, 1]); 0 for no values.
double percentileNearestRank(std::vector<double> values, double fraction);

/// A speed/accuracy run: lower time and higher PSNR are better.
struct TradeoffPoint {
  double ms = 0.0;
  double psnr = 0.0;
};

/// For each point, whether no other point is at least as fast and at least as accurate while strictly better in one.
std::vector<bool> paretoFront(const std::vector<TradeoffPoint>& points);

}  // namespace sosvr
