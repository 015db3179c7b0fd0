#include "sosvr/gles/analysis_reference.hpp"

#include <algorithm>

#include "sosvr/core/error.hpp"
#include "sosvr/core/render/render_presets.hpp"
#include "sosvr/core/scenes/ground_truth.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"

namespace sosvr::gles {

std::string_view referenceKindName(ReferenceKind kind) {
  switch (kind) {
    case ReferenceKind::Scene: return "scene";
    case ReferenceKind::Stored: return "stored";
    case ReferenceKind::Quality: return "quality";
  }
  return "unknown";
}

ReferenceViews tracedReference(const Scene& scene, const std::vector<EyeCamera>& eyes, const std::function<void(double)>& progress) {
  ReferenceViews out{ReferenceKind::Scene, eyes, {}};
  for (const EyeCamera& eye : eyes) {
    TraceOptions trace;
    trace.samplesPerAxis = 2;
    out.truths.push_back(traceEyeView(scene, eye, trace).color);
    if (progress) progress(static_cast<double>(out.truths.size()) / static_cast<double>(eyes.size()));
  }
  return out;
}

ReferenceViews storedReference(const std::filesystem::path& groundTruthFolder, int maxViews) {
  const GroundTruthIndex index = readGroundTruthIndex(groundTruthFolder);
  if (index.views.empty()) throw Error((groundTruthFolder / "poses.csv").string() + ": no views to score against");
  ReferenceViews out{ReferenceKind::Stored, {}, {}};
  const size_t count = index.views.size(), taken = std::min(count, static_cast<size_t>(std::max(maxViews, 1)));
  for (size_t k = 0; k < taken; ++k) {
    const TrajectorySample& view = index.views[k * count / taken];
    out.eyes.push_back(EyeCamera{view.pose, index.camera.fov, index.camera.width, index.camera.height});
    out.truths.push_back(readGroundTruthView(groundTruthFolder, view.name, index.camera).color);
  }
  return out;
}

ReferenceViews qualityReference(SosRenderer& renderer, const std::vector<EyeCamera>& eyes) {
  ReferenceViews out{ReferenceKind::Quality, eyes, {}};
  const RenderSettings& quality = renderPreset("quality").settings;
  for (const EyeCamera& eye : eyes) {
    renderer.renderEye(eye, quality);
    out.truths.push_back(renderer.readColor());
  }
  return out;
}

}  // namespace sosvr::gles
