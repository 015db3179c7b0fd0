#include "sosvr/hmd/optics/visibility_mask.hpp"

#include <algorithm>
#include <cmath>

#include "sosvr/hmd/optics/viewer_profile.hpp"

namespace sosvr::hmd {

VisibilityMask visibilityMask(const DistortionMesh& mesh, int width, int height, double marginPixels) {
  const int columns = (width + kVisibilityCellPixels - 1) / kVisibilityCellPixels;
  const int rows = (height + kVisibilityCellPixels - 1) / kVisibilityCellPixels;
  std::vector<std::uint8_t> sampled(static_cast<size_t>(columns) * rows, 0);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int channel = 0; channel < 3; ++channel) {
      double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
      for (size_t v = 0; v < 3; ++v) {
        const DistortionVertex& vertex = mesh.vertices[mesh.indices[t + v]];
        const float* uv = channel == 0 ? vertex.uv_red : channel == 1 ? vertex.uv_green : vertex.uv_blue;
        x0 = std::min(x0, uv[0] * double(width)), x1 = std::max(x1, uv[0] * double(width));
        y0 = std::min(y0, uv[1] * double(height)), y1 = std::max(y1, uv[1] * double(height));
      }
      // Coordinates outside the eye buffer read black, not the buffer: only the part inside is sampled.
      x0 = std::max(x0, 0.0), y0 = std::max(y0, 0.0), x1 = std::min(x1, double(width)), y1 = std::min(y1, double(height));
      if (!(x0 <= x1 && y0 <= y1)) continue;
      const int c0 = std::max(0, static_cast<int>(std::floor((x0 - marginPixels) / kVisibilityCellPixels)));
      const int c1 = std::min(columns - 1, static_cast<int>(std::floor((x1 + marginPixels) / kVisibilityCellPixels)));
      const int r0 = std::max(0, static_cast<int>(std::floor((y0 - marginPixels) / kVisibilityCellPixels)));
      const int r1 = std::min(rows - 1, static_cast<int>(std::floor((y1 + marginPixels) / kVisibilityCellPixels)));
      for (int r = r0; r <= r1; ++r) std::fill_n(sampled.begin() + static_cast<std::ptrdiff_t>(r) * columns + c0, c1 - c0 + 1, 1);
    }
  }
  auto tangent = [&](int px, int py) {
    return glm::vec2(tangentFromEyeUv(mesh.eye_fov, {double(std::min(px, width)) / width, double(std::min(py, height)) / height}));
  };
  // Each row's runs of unsampled cells as one rectangle: two triangles.
  VisibilityMask out;
  std::vector<glm::vec2>& triangles = out.hiddenTriangles;
  double hiddenPixels = 0.0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns;) {
      if (sampled[static_cast<size_t>(r) * columns + c]) {
        ++c;
        continue;
      }
      int end = c;
      while (end < columns && !sampled[static_cast<size_t>(r) * columns + end]) ++end;
      const glm::vec2 a = tangent(c * kVisibilityCellPixels, r * kVisibilityCellPixels),
                      b = tangent(end * kVisibilityCellPixels, r * kVisibilityCellPixels);
      const glm::vec2 d = tangent(c * kVisibilityCellPixels, (r + 1) * kVisibilityCellPixels),
                      e = tangent(end * kVisibilityCellPixels, (r + 1) * kVisibilityCellPixels);
      triangles.insert(triangles.end(), {a, b, e, a, e, d});
      hiddenPixels += double(std::min(end * kVisibilityCellPixels, width) - c * kVisibilityCellPixels) *
                      (std::min((r + 1) * kVisibilityCellPixels, height) - r * kVisibilityCellPixels);
      c = end;
    }
  out.hiddenFraction = hiddenPixels / (double(width) * height);
  return out;
}

}  // namespace sosvr::hmd
