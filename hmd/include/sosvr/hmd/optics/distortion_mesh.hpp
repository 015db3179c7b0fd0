#pragma once
// The distortion mesh (a CPU value type, no GL, as Cardboard's): a grid over one eye's viewport whose vertices carry
// the eye-buffer coordinates to sample per colour channel. The GL pass only uploads and draws it; between vertices
// the GPU interpolates linearly, which is the mesh's only approximation (measured in tests/hmd).
#include <cstdint>
#include <span>
#include <vector>

#include "sosvr/hmd/optics/viewer_profile.hpp"

namespace sosvr::hmd {

/// Eight floats, in the layout the GL pass reads: the viewport NDC position (y up), then u, v per channel
/// (v from the eye buffer's top row).
struct DistortionVertex {
  float position[2];
  float uv_red[2];
  float uv_green[2];
  float uv_blue[2];
};
static_assert(sizeof(DistortionVertex) == 8 * sizeof(float));

struct DistortionMesh {
  int columns = 0, rows = 0;  ///< quads
  Fov eye_fov;                ///< the FOV the eye buffer must be rendered with
  std::vector<DistortionVertex> vertices;
  std::vector<uint32_t> indices;  ///< triangles

  /// The vertices as the flat float array a GL upload takes (eight per vertex).
  std::span<const float> vertexFloats() const { return {reinterpret_cast<const float*>(vertices.data()), vertices.size() * 8}; }
};

/// `columns` × `rows` quads over the eye's viewport (at least 1 × 1). The interpolation error falls as 1/n²; at the
/// default 96 × 96 it is 0.32 px on a 1344 × 1600 eye buffer for the DK2 profile (1.2 px at 48, 0.18 px at 128;
/// docs/hmd.md has the table), and the mesh is 300 KB.
inline constexpr int kDefaultDistortionGrid = 96;
DistortionMesh buildDistortionMesh(const ViewerProfile& profile, Eye eye, int columns = kDefaultDistortionGrid,
                                   int rows = kDefaultDistortionGrid);

}  // namespace sosvr::hmd
