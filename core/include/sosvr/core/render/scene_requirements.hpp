#pragma once
// What a dataset requires of the renderer at an eye resolution (`sosvr analyze`): how near and how far its content
// is, how much of it is far field (resolved by direction alone), and how much parallax a head moving inside the SOS
// viewing volume (the cylinder of radius ρ and half height λ) sees, and so which degrees of freedom the content needs.
#include <array>

#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"

namespace sosvr {

struct SceneRequirements {
  double nearestDepth = 0.0;        ///< smallest finite depth of any panorama, meters (+∞ when none is finite)
  double farFieldDistance = 0.0;    ///< beyond it parallax stays under half a pixel from anywhere in the volume
  std::array<double, 4> farFraction{};  ///< per panorama (kPanoramas order): samples beyond farFieldDistance or at ∞
  double horizontalParallaxPixels = 0.0;  ///< of the nearest point, across the volume's diameter 2ρ
  double verticalParallaxPixels = 0.0;    ///< of the nearest point, across its height 2λ
  int degreesOfFreedom = 6;         ///< 3 when neither parallax reaches half a pixel, 5 when only the vertical stays below
};

/// The requirements of `dataset` for eyes like `eye` (its size and field of view; its pose is ignored).
SceneRequirements analyzeSceneRequirements(const SosDataset& dataset, const EyeCamera& eye);
/// The same for a dataset read for upload: only its depth is read.
SceneRequirements analyzeSceneRequirements(const SosTexels& texels, const EyeCamera& eye);

}  // namespace sosvr
