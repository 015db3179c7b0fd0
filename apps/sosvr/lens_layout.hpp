#pragma once
// A headset's eyes as a gles::StereoOutput takes them, from its viewer profile: each eye over the FOV its lens shows,
// its distortion mesh onto the panel, and what the mesh never samples (not shaded).
#include <array>
#include <memory>

#include "sosvr/gles/stereo_output.hpp"
#include "sosvr/hmd/optics/distortion_mesh.hpp"
#include "sosvr/hmd/optics/viewer_profile.hpp"

namespace sosvr::app {

class Lenses {
 public:
  /// Both eyes' meshes at `grid` × `grid` quads.
  Lenses(const hmd::ViewerProfile& viewer, int grid);

  /// Eye buffers of width × height through these lenses; with `hideUnseen`, what the lens never shows is not shaded
  /// (exact: every pixel the mesh samples is the same).
  gles::StereoLayout layout(int eyeWidth, int eyeHeight, bool hideUnseen) const;
  /// The FOV each eye is rendered with (both lenses' are printed from the left's).
  const Fov& eyeFov(int side) const { return (*meshes_)[static_cast<std::size_t>(side)].eye_fov; }
  /// The eyes' mean share of pixels never shown at that size and margin.
  double hiddenFraction(int eyeWidth, int eyeHeight, double marginPixels) const;
  const hmd::ViewerProfile& viewer() const { return viewer_; }

 private:
  hmd::ViewerProfile viewer_;
  std::shared_ptr<const std::array<hmd::DistortionMesh, 2>> meshes_;  // shared with the layouts' hidden areas
};

}  // namespace sosvr::app
