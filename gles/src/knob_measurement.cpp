#include "sosvr/gles/knob_measurement.hpp"

#include <algorithm>
#include <limits>

#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"

namespace sosvr::gles {

std::vector<MeasuredKnobPoint> measureKnobPoints(SosRenderer& renderer, const std::vector<EyeCamera>& eyes,
                                                 const std::vector<ColorImage>& truths, const std::vector<KnobPoint>& points,
                                                 const std::function<void(double)>& progress) {
  std::vector<MeasuredKnobPoint> out;
  for (size_t p = 0; p < points.size(); ++p) {
    MeasuredKnobPoint m{points[p]};
    renderer.renderEye(eyes.front(), m.point.settings);  // compiles this point's variants
    std::vector<double> times;
    double psnrSum = 0.0, farSum = 0.0;
    for (size_t e = 0; e < eyes.size(); ++e) {
      const EyeStats stats = renderer.renderEye(eyes[e], m.point.settings);
      times.push_back(stats.frameMs());
      const int tiles = stats.tilesDrawn + stats.tilesCulled + stats.tilesFarField;
      farSum += tiles > 0 ? static_cast<double>(stats.tilesFarField) / tiles : 0.0;
      psnrSum += psnr(renderer.readColor(), truths[e]);
      times.push_back(renderer.renderEye(eyes[e], m.point.settings).frameMs());  // twice: the machine is noisy
    }
    m.frameMs = median(times);
    m.psnr = psnrSum / static_cast<double>(eyes.size());
    m.farTileFraction = farSum / static_cast<double>(eyes.size());
    out.push_back(m);
    if (progress) progress((p + 1.0) / static_cast<double>(points.size()));
  }
  return out;
}

std::vector<MeasuredKnobPoint> worstOverFrames(const std::vector<std::vector<MeasuredKnobPoint>>& frames) {
  std::vector<MeasuredKnobPoint> out = frames.front();
  double referenceSum = 0.0;
  for (const auto& frame : frames) referenceSum += frame.front().psnr;
  const double reference = referenceSum / static_cast<double>(frames.size());
  for (size_t p = 0; p < out.size(); ++p) {
    double ms = 0.0, far = 0.0, worstLoss = -std::numeric_limits<double>::infinity();
    for (const auto& frame : frames) {
      ms += frame[p].frameMs;
      far += frame[p].farTileFraction;
      worstLoss = std::max(worstLoss, frame.front().psnr - frame[p].psnr);
    }
    out[p].frameMs = ms / static_cast<double>(frames.size());
    out[p].farTileFraction = far / static_cast<double>(frames.size());
    out[p].psnr = reference - worstLoss;
  }
  return out;
}

ColorLevels colorLevelsFor(const std::vector<KnobPoint>& points) {
  for (const KnobPoint& p : points)
    if (colorLevelsFor(p.settings) == ColorLevels::MipChain) return ColorLevels::MipChain;
  return ColorLevels::Base;
}

const MeasuredKnobPoint& cheapestWithin(const std::vector<MeasuredKnobPoint>& measured, double maxLossDb) {
  const MeasuredKnobPoint* best = &measured.front();
  for (const auto& m : measured)
    if (m.psnr >= measured.front().psnr - maxLossDb && m.frameMs < best->frameMs) best = &m;
  return *best;
}

}  // namespace sosvr::gles
