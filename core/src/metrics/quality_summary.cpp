#include "sosvr/core/metrics/quality_summary.hpp"

#include <algorithm>
#include <cmath>

namespace sosvr {

namespace {
constexpr double kPsnrCap = 100.0;
}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double percentileNearestRank(std::vector<double> v, double fraction) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<size_t>(std::ceil(fraction * static_cast<double>(v.size())));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

QualitySummary summarize(const std::vector<ViewQuality>& views) {
  QualitySummary s;
  s.viewpoints = static_cast<int>(views.size());
  if (views.empty()) return s;
  std::vector<double> psnrs, distanceMedians, distanceP90s;
  int edgeViews = 0, interiorViews = 0;
  for (const auto& v : views) {
    s.ivpsnrMean += std::min(v.ivpsnr, kPsnrCap);
    if (!std::isnan(v.edgePsnr)) s.edgePsnrMean += std::min(v.edgePsnr, kPsnrCap), ++edgeViews;
    if (!std::isnan(v.interiorPsnr)) s.interiorPsnrMean += std::min(v.interiorPsnr, kPsnrCap), ++interiorViews;
    distanceMedians.push_back(v.distanceErrorMedian);
    distanceP90s.push_back(v.distanceErrorP90);
    s.farFieldMismatchMean += v.farFieldMismatch;
    const double p = std::min(v.psnr, kPsnrCap);
    psnrs.push_back(p);
    s.psnrMean += p;
    s.ssimMean += v.ssim;
    s.holeFractionMean += v.holeFraction;
    s.holeFractionMax = std::max(s.holeFractionMax, v.holeFraction);
  }
  const double n = static_cast<double>(views.size());
  s.psnrMean /= n;
  s.ivpsnrMean /= n;
  s.edgePsnrMean = edgeViews ? s.edgePsnrMean / edgeViews : 0.0;
  s.interiorPsnrMean = interiorViews ? s.interiorPsnrMean / interiorViews : 0.0;
  s.ssimMean /= n;
  s.holeFractionMean /= n;
  s.farFieldMismatchMean /= n;
  s.distanceErrorMedian = median(distanceMedians);
  s.distanceErrorP90 = median(distanceP90s);
  s.psnrMedian = median(psnrs);
  s.psnrP5 = percentileNearestRank(psnrs, 0.05);
  return s;
}

std::vector<bool> paretoFront(const std::vector<TradeoffPoint>& points) {
  std::vector<bool> front(points.size(), true);
  for (size_t i = 0; i < points.size(); ++i)
    for (size_t j = 0; j < points.size() && front[i]; ++j) {
      if (i == j) continue;
      const bool asGood = points[j].ms <= points[i].ms && points[j].psnr >= points[i].psnr;
      const bool better = points[j].ms < points[i].ms || points[j].psnr > points[i].psnr;
      if (asGood && better) front[i] = false;
    }
  return front;
}

}  // namespace sosvr
