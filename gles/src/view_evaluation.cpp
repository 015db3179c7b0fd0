#include "sosvr/gles/view_evaluation.hpp"

#include "sosvr/core/metrics/metrics.hpp"
#include "sosvr/core/metrics/view_quality.hpp"

namespace sosvr::gles {

ViewQuality evaluateView(SosRenderer& renderer, const Scene& scene, const EyeCamera& eye, const RenderSettings& settings,
                         int groundTruthSamples) {
  TraceOptions trace;
  trace.samplesPerAxis = groundTruthSamples;
  return evaluateView(renderer, traceEyeView(scene, eye, trace), eye, settings);
}

ViewQuality evaluateView(SosRenderer& renderer, const EyeView& truth, const EyeCamera& eye, const RenderSettings& settings) {
  const EyeStats stats = renderer.renderEye(eye, settings);
  return evaluateRenderedView(renderer, renderer.readColor(), truth, stats.holeFraction);
}

ViewQuality evaluateRenderedView(SosRenderer& renderer, const ColorImage& rendered, const EyeView& truth, double holeFraction) {
  ViewQuality q = colorQuality(rendered, truth);
  q.holeFraction = holeFraction;
  const std::vector<std::uint8_t> holes = renderer.readHoles();
  const DistanceAgreement agreement = compareDistances(renderer.readDistance(), truth.distance, &holes);
  std::vector<double> errors(agreement.relativeErrors.begin(), agreement.relativeErrors.end());
  q.distanceErrorMedian = median(errors);
  q.distanceErrorP90 = percentileNearestRank(std::move(errors), 0.9);
  q.farFieldMismatch = agreement.pixels ? static_cast<double>(agreement.farFieldMismatches) / static_cast<double>(agreement.pixels) : 0.0;
  return q;
}

}  // namespace sosvr::gles
