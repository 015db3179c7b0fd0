#include "sosvr/core/metrics/view_quality.hpp"

#include <algorithm>
#include <cmath>

#include "sosvr/core/data/yuv_image.hpp"
#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/metrics/view_metrics.hpp"

namespace sosvr {

ViewQuality colorQuality(const ColorImage& rendered, const EyeView& truth) {
  ViewQuality q;
  q.psnr = psnr(rendered, truth.color);
  q.ssim = ssim(rendered, truth.color);
  q.ivpsnr = ivPsnr(yuvFromColor(truth.color), yuvFromColor(rendered));
  // psnr's mask marks the pixels left out: the interior for edge PSNR, the edges for its complement.
  const std::vector<std::uint8_t> edges = depthEdgeMask(truth.distance);
  const auto edgeCount = std::count(edges.begin(), edges.end(), 1);
  std::vector<std::uint8_t> interior(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) interior[i] = edges[i] ? 0 : 1;
  q.edgePsnr = edgeCount > 0 ? psnr(rendered, truth.color, &interior) : NAN;
  q.interiorPsnr = edgeCount < static_cast<std::ptrdiff_t>(edges.size()) ? psnr(rendered, truth.color, &edges) : NAN;
  return q;
}

ViewQuality shownQuality(const ColorImage& rendered, const EyeView& truth, const std::vector<std::uint8_t>& shown) {
  ViewQuality q;
  // psnr's mask marks the pixels left out.
  std::vector<std::uint8_t> hidden(shown.size()), interiorOrHidden(shown.size()), edgeOrHidden(shown.size());
  const std::vector<std::uint8_t> edges = depthEdgeMask(truth.distance);
  std::ptrdiff_t edgeCount = 0, interiorCount = 0;
  for (size_t i = 0; i < shown.size(); ++i) {
    hidden[i] = !shown[i];
    interiorOrHidden[i] = !shown[i] || !edges[i];
    edgeOrHidden[i] = !shown[i] || edges[i];
    edgeCount += shown[i] && edges[i];
    interiorCount += shown[i] && !edges[i];
  }
  q.psnr = psnr(rendered, truth.color, &hidden);
  q.ssim = NAN;
  q.ivpsnr = ivPsnr(yuvFromColor(truth.color), yuvFromColor(rendered), false, &shown);
  q.edgePsnr = edgeCount > 0 ? psnr(rendered, truth.color, &interiorOrHidden) : NAN;
  q.interiorPsnr = interiorCount > 0 ? psnr(rendered, truth.color, &edgeOrHidden) : NAN;
  return q;
}

}  // namespace sosvr
