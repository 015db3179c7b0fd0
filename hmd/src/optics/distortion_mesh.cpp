#include "sosvr/hmd/optics/distortion_mesh.hpp"

#include <algorithm>

namespace sosvr::hmd {

DistortionMesh buildDistortionMesh(const ViewerProfile& profile, Eye eye, int columns, int rows) {
  DistortionMesh mesh;
  mesh.columns = std::max(columns, 1);
  mesh.rows = std::max(rows, 1);
  mesh.eye_fov = eyeFov(profile, eye);
  for (int j = 0; j <= mesh.rows; ++j)
    for (int i = 0; i <= mesh.columns; ++i) {
      const glm::dvec2 ndc(2.0 * i / mesh.columns - 1.0, 2.0 * j / mesh.rows - 1.0);
      DistortionVertex v{};
      v.position[0] = static_cast<float>(ndc.x);
      v.position[1] = static_cast<float>(ndc.y);
      float* uvs[3] = {v.uv_red, v.uv_green, v.uv_blue};
      for (int c = 0; c < 3; ++c) {
        const glm::dvec2 uv = eyeUvFromTangent(mesh.eye_fov, tangentFromScreen(profile, eye, ndc, c));
        uvs[c][0] = static_cast<float>(uv.x);
        uvs[c][1] = static_cast<float>(uv.y);
      }
      mesh.vertices.push_back(v);
    }
  const auto at = [&](int i, int j) { return static_cast<uint32_t>(j * (mesh.columns + 1) + i); };
  for (int j = 0; j < mesh.rows; ++j)
    for (int i = 0; i < mesh.columns; ++i)
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  return mesh;
}

}  // namespace sosvr::hmd
