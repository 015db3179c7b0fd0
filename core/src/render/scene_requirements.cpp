#include "sosvr/core/render/scene_requirements.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sosvr/core/geometry/render_geometry.hpp"

namespace sosvr {

namespace {

SceneRequirements requirementsOf(const SosParams& params, const std::array<const DepthImage*, 4>& depths, const EyeCamera& eye) {
  SceneRequirements r;
  r.nearestDepth = std::numeric_limits<double>::infinity();
  for (const DepthImage* depth : depths)
    for (float d : depth->values)
      if (std::isfinite(d)) r.nearestDepth = std::min(r.nearestDepth, static_cast<double>(d));
  // The far-field distance of an eye on the volume's rim, where it is largest.
  EyeCamera rim = eye;
  rim.pose.position = {params.radius, params.halfHeight, 0.0};
  r.farFieldDistance = farFieldDistance(params, rim);
  for (size_t k = 0; k < 4; ++k) {
    const auto& values = depths[k]->values;
    const auto far = std::count_if(values.begin(), values.end(), [&](float d) { return !(d <= r.farFieldDistance); });
    r.farFraction[k] = values.empty() ? 0.0 : static_cast<double>(far) / static_cast<double>(values.size());
  }
  // A baseline b shifts a point at distance d by up to b / d radians.
  const double pixel = pixelAngle(eye);
  r.horizontalParallaxPixels = 2.0 * params.radius / r.nearestDepth / pixel;
  r.verticalParallaxPixels = 2.0 * params.halfHeight / r.nearestDepth / pixel;
  r.degreesOfFreedom = r.horizontalParallaxPixels < 0.5 && r.verticalParallaxPixels < 0.5 ? 3 : r.verticalParallaxPixels < 0.5 ? 5 : 6;
  return r;
}

}  // namespace

SceneRequirements analyzeSceneRequirements(const SosDataset& dataset, const EyeCamera& eye) {
  const auto& p = dataset.panoramas;
  return requirementsOf(dataset.manifest.params, {&p[0].depth, &p[1].depth, &p[2].depth, &p[3].depth}, eye);
}

SceneRequirements analyzeSceneRequirements(const SosTexels& texels, const EyeCamera& eye) {
  const auto& p = texels.panoramas;
  return requirementsOf(texels.manifest.params, {&p[0].depth, &p[1].depth, &p[2].depth, &p[3].depth}, eye);
}

}  // namespace sosvr
