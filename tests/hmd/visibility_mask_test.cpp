// The part of an eye buffer a lens mesh never samples: conservative (no cell holding a sampled coordinate, or one
// within the margin, is hidden), the corners where a mesh leaves them unsampled, shrinking as the margin grows.
#include <cmath>

#include <gtest/gtest.h>

#include "sosvr/hmd/optics/viewer_profile.hpp"
#include "sosvr/hmd/optics/visibility_mask.hpp"

namespace sosvr::hmd {
namespace {

constexpr int kWidth = 1344, kHeight = 1600;

// Whether pixel (x, y) of the eye buffer lies under a hidden triangle (the mask's rectangles, tested by their
// corners in tangent space: they are axis-aligned there).
bool hiddenAt(const VisibilityMask& mask, const Fov& fov, double x, double y) {
  const double tx = std::tan(fov.angleLeft) + x / kWidth * (std::tan(fov.angleRight) - std::tan(fov.angleLeft));
  const double ty = std::tan(fov.angleUp) - y / kHeight * (std::tan(fov.angleUp) - std::tan(fov.angleDown));
  for (size_t t = 0; t < mask.hiddenTriangles.size(); t += 6) {
    const glm::vec2 a = mask.hiddenTriangles[t], e = mask.hiddenTriangles[t + 2];
    if (tx >= std::min(a.x, e.x) && tx <= std::max(a.x, e.x) && ty >= std::min(a.y, e.y) && ty <= std::max(a.y, e.y)) return true;
  }
  return false;
}

TEST(VisibilityMask, HidesOnlyCellsNoChannelSamplesAndShrinksWithTheMargin) {
  for (const char* name : {"rift_dk2", "rift_cv1", "cardboard_v2"}) {
    const ViewerProfile profile = readViewerProfile(std::string(SOSVR_SOURCE_DIR "/profiles/") + name + ".json");
    const DistortionMesh mesh = buildDistortionMesh(profile, Eye::Left, 48, 48);
    const double margin = 10.0;
    const VisibilityMask mask = visibilityMask(mesh, kWidth, kHeight, margin);
    ASSERT_EQ(mask.hiddenTriangles.size() % 6, 0u);
    // Every coordinate a triangle interpolates (its corners, edge midpoints and centroid, per channel) and the
    // pixels within the margin of it are left visible.
    int checked = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
      for (int c = 0; c < 3; ++c) {
        auto uv = [&](size_t v) {
          const DistortionVertex& vertex = mesh.vertices[mesh.indices[t + v]];
          const float* p = c == 0 ? vertex.uv_red : c == 1 ? vertex.uv_green : vertex.uv_blue;
          return glm::dvec2(p[0] * kWidth, p[1] * kHeight);
        };
        const glm::dvec2 a = uv(0), b = uv(1), d = uv(2);
        for (const glm::dvec2& p : {a, b, d, (a + b) / 2.0, (b + d) / 2.0, (a + d) / 2.0, (a + b + d) / 3.0}) {
          if (p.x < 0 || p.y < 0 || p.x > kWidth || p.y > kHeight) continue;  // read as black, not from the buffer
          for (const glm::dvec2& o : {glm::dvec2(0, 0), glm::dvec2(margin - 0.5, 0), glm::dvec2(0, -margin + 0.5)}) {
            const glm::dvec2 q = glm::clamp(p + o, glm::dvec2(0.5), glm::dvec2(kWidth - 0.5, kHeight - 0.5));
            ASSERT_FALSE(hiddenAt(mask, mesh.eye_fov, q.x, q.y)) << name << ": sampled pixel " << q.x << ", " << q.y << " hidden";
            ++checked;
          }
        }
      }
    EXPECT_GT(checked, 10000);
    EXPECT_FALSE(hiddenAt(mask, mesh.eye_fov, kWidth / 2.0, kHeight / 2.0)) << name;
    const VisibilityMask wider = visibilityMask(mesh, kWidth, kHeight, 40.0);
    if (std::string(name) != "cardboard_v2") {
      // The Rifts' eye FOV runs through the screen's edges at the lens centre; the screen's corners, pulled outward
      // by the lens, reach past the eye buffer's corners, so the mesh samples all of it.
      EXPECT_EQ(mask.hiddenFraction, 0.0) << name;
      continue;
    }
    // Cardboard's mesh leaves the eye buffer's corners unsampled.
    EXPECT_TRUE(hiddenAt(mask, mesh.eye_fov, 2, 2)) << name;
    EXPECT_GT(mask.hiddenFraction, 0.04) << name;
    EXPECT_LT(mask.hiddenFraction, 0.2) << name;
    EXPECT_LT(wider.hiddenFraction, mask.hiddenFraction) << name;
    std::printf("[ %s ] %.1f%% of the eye buffer hidden at a %.0f px margin, %.1f%% at 40 px\n", name, 100.0 * mask.hiddenFraction, margin,
                100.0 * wider.hiddenFraction);
  }
}

}  // namespace
}  // namespace sosvr::hmd
