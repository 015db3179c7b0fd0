#include "sosvr/hmd/optics/panel_truth.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "sosvr/core/data/interruption.hpp"
#include "sosvr/core/render/parallel_rows.hpp"

namespace sosvr::hmd {

namespace {

struct LensRay {
  glm::dvec3 direction;  // eye frame
  bool inBuffer;         // inside its eye buffer's field of view
};

// The eye-frame direction panel point (x, y) shows in `channel` (x, y in panel pixels, row 0 at the top).
LensRay lensRay(const ViewerProfile& p, const std::array<Fov, 2>& fovs, double x, double y, int channel) {
  const double half = p.screen_width_px / 2.0;
  const int side = x < half ? 0 : 1;
  const glm::dvec2 ndc(2.0 * (x - side * half) / half - 1.0, 1.0 - 2.0 * y / p.screen_height_px);
  const glm::dvec2 tangent = tangentFromScreen(p, side == 0 ? Eye::Left : Eye::Right, ndc, channel);
  const glm::dvec2 uv = eyeUvFromTangent(fovs[static_cast<size_t>(side)], tangent);
  return {glm::normalize(glm::dvec3(tangent, -1.0)), uv.x >= 0.0 && uv.x <= 1.0 && uv.y >= 0.0 && uv.y <= 1.0};
}

}  // namespace

PanelTruth tracePanelTruth(const Scene& scene, const ViewerProfile& p, const std::array<Pose, 2>& eyes, const TraceOptions& options) {
  const int width = p.screen_width_px, height = p.screen_height_px;
  const std::array<Fov, 2> fovs{eyeFov(p, Eye::Left), eyeFov(p, Eye::Right)};
  // Without chromatic aberration the three channels share one ray: traced once.
  const bool chromatic = p.chromatic[0] != p.chromatic[1] || p.chromatic[1] != p.chromatic[2];
  const int n = std::max(1, options.samplesPerAxis);
  PanelTruth out{ColorImage(width, height), DepthImage(width, height), std::vector<std::uint8_t>(static_cast<size_t>(width) * height, 0)};
  parallelRows(
      height, options.threads,
      [&](int v) {
        throwIfInterrupted();
        for (int u = 0; u < width; ++u) {
          const Pose& eye = eyes[u < width / 2 ? 0 : 1];
          bool shown = true;
          for (int c = 0; c < 3; ++c) shown = shown && lensRay(p, fovs, u + 0.5, v + 0.5, c).inBuffer;
          out.shown[static_cast<size_t>(v) * width + u] = shown;
          // The distance also where the buffer ends, so that its border is no depth edge.
          double distance = 0.0;
          scene.radiance(eye.position, eye.directionToWorld(lensRay(p, fovs, u + 0.5, v + 0.5, 1).direction), &distance);
          out.distance.set(u, v, static_cast<float>(distance));
          glm::dvec3 sum(0.0);
          for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b) {
              const double x = u + (a + 0.5) / n, y = v + (b + 0.5) / n;
              for (int c = 0; c < (chromatic ? 3 : 1); ++c) {
                const LensRay ray = lensRay(p, fovs, x, y, chromatic ? c : 1);
                if (!ray.inBuffer) continue;  // black in this channel, as the pass draws it
                const glm::dvec3 radiance = scene.radiance(eye.position, eye.directionToWorld(ray.direction));
                if (chromatic) sum[c] += radiance[c];
                else sum += radiance;
              }
            }
          out.color.set(u, v, glm::vec3(sum / static_cast<double>(n * n)));
        }
      },
      options.progress);
  return out;
}

}  // namespace sosvr::hmd
