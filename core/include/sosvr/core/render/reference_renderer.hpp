#pragma once
// The renderer's algorithm on the CPU in double precision (slow, exact): splat, closing, lookup and merge, hole fill.
// The GLES renderer is tested against it, and it is the accuracy reference of the knobs.
#include <cstdint>
#include <vector>

#include "sosvr/core/data/sos_dataset.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

/// One rendered eye: linear colour, merged distance from the eye (+∞ for far field and holes), and the hole mask
/// (1 where no hypothesis covered the pixel, before hole filling).
struct RenderedEye {
  ColorImage color;
  DepthImage distance;
  std::vector<std::uint8_t> holes;
  double holeFraction = 0.0;
};

/// Renders `eye` (its size is the output size; settings.eyeScale renders at that scale and the result stays at that
/// size; above 1 its holes stay unfilled, for reduceSupersampled, which fills them at the output size).
/// Throws sosvr::Error for a footprint lookup (GLES-only: its level comes from screen-space derivatives).
RenderedEye renderReference(const SosDataset& dataset, const EyeCamera& eye, const RenderSettings& settings);

/// The eye actually rendered for an output eye and an eye scale: same pose and field of view, size scaled.
EyeCamera scaledEye(const EyeCamera& eye, double eyeScale);

}  // namespace sosvr
