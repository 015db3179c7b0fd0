#pragma once
// The part of an eye buffer a distortion mesh never samples (the corners a lens does not show), as triangles the
// renderer need not shade (gles::HiddenArea): the distortion-mesh counterpart of OpenXR's hidden triangle mesh.
#include <vector>

#include <glm/vec2.hpp>

#include "sosvr/hmd/optics/distortion_mesh.hpp"

namespace sosvr::hmd {

/// Cells of this many eye pixels per side are hidden whole or not at all.
inline constexpr int kVisibilityCellPixels = 8;

struct VisibilityMask {
  /// Triangles (three vertices each) on the eye's z = −1 plane: tan of the angle right, tan of the angle up.
  std::vector<glm::vec2> hiddenTriangles;
  double hiddenFraction = 0.0;  ///< of the eye buffer's pixels
};

/// The cells of a `width` × `height` eye buffer (rendered over `mesh.eye_fov`) that no colour channel of any mesh
/// triangle samples within `marginPixels` (the sampler's footprint and whatever later reads neighbours).
/// Conservative: a cell is kept wherever a triangle's bounding box of coordinates, widened by the margin, reaches it.
VisibilityMask visibilityMask(const DistortionMesh& mesh, int width, int height, double marginPixels);

}  // namespace sosvr::hmd
