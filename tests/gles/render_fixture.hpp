#pragma once
// Small traced datasets and ground-truth views for the renderer's GL tests. Sizes are chosen so that panorama and eye
// sample the sphere equally densely (512 px per 360° against 128 px per 90°): resampling, not resolution, is measured.
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/scenes/builtin_scenes.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/viewpoints.hpp"

namespace sosvr::test {

inline constexpr int kTestPanoramaWidth = 512;
inline constexpr int kTestEyeSize = 128;

inline TraceOptions traceOptions(int samplesPerAxis) {
  TraceOptions o;
  o.samplesPerAxis = samplesPerAxis;
  return o;
}

inline SosDataset traceTestDataset(const Scene& scene, const SosParams& params = {}) {
  return traceSos(scene, params, kTestPanoramaWidth, kTestPanoramaWidth / 2, traceOptions(2));
}

/// An eye at `position` turned by `yaw` about +y, then pitched by `pitch` about its own +x (radians).
inline Pose poseLooking(const glm::dvec3& position, double yaw, double pitch) {
  return Pose{position, glm::angleAxis(yaw, glm::dvec3(0, 1, 0)) * glm::angleAxis(pitch, glm::dvec3(1, 0, 0))};
}

inline EyeCamera testEye(const Pose& pose, int size = kTestEyeSize) {
  return EyeCamera{pose, Fov::symmetricDegrees(90.0, 90.0), size, size};
}

}  // namespace sosvr::test
