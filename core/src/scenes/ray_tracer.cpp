#include "sosvr/core/scenes/ray_tracer.hpp"

#include <cmath>

#include "sosvr/core/data/interruption.hpp"
#include "sosvr/core/error.hpp"
#include "sosvr/core/geometry/panorama_grid.hpp"
#include "sosvr/core/render/parallel_rows.hpp"

namespace sosvr {

namespace {

void checkSize(int width, int height, const char* what) {
  if (width <= 0 || height <= 0 || width > 65536 || height > 65536)
    throw Error(std::string(what) + " size " + std::to_string(width) + "x" + std::to_string(height) + " is not valid");
}

}  // namespace

PanoramaImages tracePanorama(const Scene& scene, const SosParams& params, PanoramaId id, int width, int height,
                             const TraceOptions& options) {
  checkSize(width, height, "panorama");
  params.validate();
  const PanoramaGrid grid{width, height};
  const int n = std::max(1, options.samplesPerAxis);
  PanoramaImages out{ColorImage(width, height), DepthImage(width, height)};
  parallelRows(
      height, options.threads,
      [&](int i) {
        throwIfInterrupted();
        for (int j = 0; j < width; ++j) {
          const double centreAz = grid.azimuth(j + 0.5), centreEl = grid.elevation(i + 0.5);
          double distance = 0.0;
          const glm::dvec3 centre = scene.radiance(rayOrigin(params, id, centreAz, centreEl),
                                                   rayDirection(centreAz, centreEl), &distance);
          out.depth.set(j, i, static_cast<float>(distance));
          glm::dvec3 sum(0.0);
          if (n == 1) {
            sum = centre;
          } else {
            for (int a = 0; a < n; ++a) {
              for (int b = 0; b < n; ++b) {
                // Each sub-ray has its own origin: A depends on (θ, φ) too.
                const double az = grid.azimuth(j + (a + 0.5) / n), el = grid.elevation(i + (b + 0.5) / n);
                sum += scene.radiance(rayOrigin(params, id, az, el), rayDirection(az, el));
              }
            }
            sum /= static_cast<double>(n * n);
          }
          out.color.set(j, i, glm::vec3(sum));
        }
      },
      options.progress);
  return out;
}

SosDataset traceSos(const Scene& scene, const SosParams& params, int width, int height, const TraceOptions& options) {
  SosDataset dataset;
  dataset.manifest.params = params;
  dataset.manifest.scene = scene.name;
  for (size_t k = 0; k < 4; ++k) {
    TraceOptions part = options;
    if (options.progress) part.progress = [&, k](double f) { options.progress((static_cast<double>(k) + f) / 4.0); };
    dataset.panoramas[k] = tracePanorama(scene, params, kPanoramas[k], width, height, part);
  }
  return dataset;
}

EyeView traceEyeView(const Scene& scene, const EyeCamera& camera, const TraceOptions& options) {
  checkSize(camera.width, camera.height, "eye view");
  camera.fov.validate();
  const int n = std::max(1, options.samplesPerAxis);
  EyeView out{ColorImage(camera.width, camera.height), DepthImage(camera.width, camera.height)};
  const glm::dvec3 eye = camera.pose.position;
  parallelRows(
      camera.height, options.threads,
      [&](int v) {
        throwIfInterrupted();
        for (int u = 0; u < camera.width; ++u) {
          double distance = 0.0;
          const glm::dvec3 centre = scene.radiance(eye, camera.pixelRay(u, v), &distance);
          out.distance.set(u, v, static_cast<float>(distance));
          glm::dvec3 sum(0.0);
          if (n == 1) {
            sum = centre;
          } else {
            for (int a = 0; a < n; ++a)
              for (int b = 0; b < n; ++b)
                sum += scene.radiance(eye, camera.pose.directionToWorld(camera.localRay(u + (a + 0.5) / n, v + (b + 0.5) / n)));
            sum /= static_cast<double>(n * n);
          }
          out.color.set(u, v, glm::vec3(sum));
        }
      },
      options.progress);
  return out;
}

}  // namespace sosvr
