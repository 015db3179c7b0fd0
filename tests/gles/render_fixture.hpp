#pragma once
// Small traced datasets and ground-truth views for the renderer's GL tests. Sizes are chosen so that panorama and eye
// sample the sphere equally densely (512 px per 360° against 128 px per 90°): resampling, not resolution, is measured.
#include <vector>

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

inline EyeCamera testEye(const Pose& pose, int size = kTestEyeSize) {
  return EyeCamera{pose, Fov::symmetricDegrees(90.0, 90.0), size, size};
}

}  // namespace sosvr::test
