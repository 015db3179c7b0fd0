#include "lens_layout.hpp"

#include "sosvr/hmd/optics/visibility_mask.hpp"

namespace sosvr::app {

Lenses::Lenses(const hmd::ViewerProfile& viewer, int grid)
    : viewer_(viewer),
      meshes_(std::make_shared<const std::array<hmd::DistortionMesh, 2>>(std::array<hmd::DistortionMesh, 2>{
          hmd::buildDistortionMesh(viewer, hmd::Eye::Left, grid, grid), hmd::buildDistortionMesh(viewer, hmd::Eye::Right, grid, grid)})) {}

gles::StereoLayout Lenses::layout(int eyeWidth, int eyeHeight, bool hideUnseen) const {
  gles::StereoLayout layout;
  for (const hmd::DistortionMesh& mesh : *meshes_) {
    const std::span<const float> floats = mesh.vertexFloats();
    layout.eyes.push_back({mesh.eye_fov, eyeWidth, eyeHeight, {floats.begin(), floats.end()}, mesh.indices});
  }
  if (hideUnseen)
    layout.hidden = [meshes = meshes_](int side, int width, int height, double margin) {
      return hmd::visibilityMask((*meshes)[static_cast<std::size_t>(side)], width, height, margin).hiddenTriangles;
    };
  return layout;
}

double Lenses::hiddenFraction(int eyeWidth, int eyeHeight, double marginPixels) const {
  double fraction = 0.0;
  for (const hmd::DistortionMesh& mesh : *meshes_) fraction += hmd::visibilityMask(mesh, eyeWidth, eyeHeight, marginPixels).hiddenFraction / 2.0;
  return fraction;
}

}  // namespace sosvr::app
