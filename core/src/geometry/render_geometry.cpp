#include "sosvr/core/geometry/render_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "sosvr/core/geometry/panorama_grid.hpp"

namespace sosvr {

std::vector<int> selectHypotheses(const SosParams& params, const Pose& eye, int count) {
  const glm::dvec3 forward = eye.directionToWorld({0.0, 0.0, -1.0});
  // Looking straight up or down the view azimuth is undefined; any azimuth then serves, θ = atan2 picks one.
  const double azimuth = std::atan2(forward.x, -forward.z);
  std::array<std::pair<double, int>, 4> byDistance;
  for (int k = 0; k < 4; ++k) {
    const PanoramaId id = kPanoramas[static_cast<size_t>(k)];
    const glm::dvec3 vantage = id.eye * params.radius * horizontalRight(azimuth) + glm::dvec3(0.0, id.plane * params.halfHeight, 0.0);
    byDistance[static_cast<size_t>(k)] = {glm::length(eye.position - vantage), k};
  }
  std::stable_sort(byDistance.begin(), byDistance.end());
  std::vector<int> chosen;
  for (int k = 0; k < std::clamp(count, 1, 4); ++k) chosen.push_back(byDistance[static_cast<size_t>(k)].second);
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

double pixelAngle(const EyeCamera& eye) {
  const double horizontal = (std::tan(eye.fov.angleRight) - std::tan(eye.fov.angleLeft)) / eye.width;
  const double vertical = (std::tan(eye.fov.angleUp) - std::tan(eye.fov.angleDown)) / eye.height;
  return std::min(horizontal, vertical);
}

double farFieldDistance(const SosParams& params, const EyeCamera& outputEye) {
  const double baseline = glm::length(outputEye.pose.position) + params.radius + params.halfHeight;
  return baseline / (0.5 * pixelAngle(outputEye));
}

int splatPointSize(double sampleAngle, double d, double t, double xn, double yn, double pixelsPerTangent, int maxSize) {
  const double pixels = sampleAngle * d / t * pixelsPerTangent * (1.0 + xn * xn + yn * yn);
  if (!(pixels > 1.0)) return 1;
  return static_cast<int>(std::min<double>(maxSize, std::ceil(pixels)));
}

int splatGuardPixels(int maxPointSize, int closingRadius) { return maxPointSize / 2 + 2 * closingRadius + 1; }

double depthSampleAngle(int width, int height, double elevation, int factor) {
  return factor * std::max(2.0 * std::numbers::pi / width * std::cos(elevation), std::numbers::pi / height);
}

}  // namespace sosvr
