#include "sosvr/gles/view_evaluation.hpp"

#include "sosvr/core/metrics.hpp"
#include "sosvr/core/ray_tracer.hpp"

namespace sosvr::gles {

ViewQuality evaluateView(SosRenderer& renderer, const Scene& scene, const EyeCamera& eye, const RenderSettings& settings,
                         int groundTruthSamples) {
  const EyeStats stats = renderer.renderEye(eye, settings);
  const ColorImage rendered = renderer.readColor();
  TraceOptions trace;
  trace.samplesPerAxis = groundTruthSamples;
  const EyeView truth = traceEyeView(scene, eye, trace);
  return {psnr(rendered, truth.color), ssim(rendered, truth.color), stats.holeFraction};
}

}  // namespace sosvr::gles
