#pragma once
// Ground truth on a headset's panel: what the wearer would see of an analytic scene through the viewer profile's
// lenses, each panel pixel's ray traced through the lens model (per colour channel where the profile has chromatic
// aberration), supersampled like the eye views' truth. A panel pixel whose direction, in some channel, lies outside
// its eye buffer's field of view shows black there, as the predistortion pass draws it, and is not "shown": scores
// count the shown pixels alone.
#include <array>
#include <cstdint>
#include <vector>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/geometry/pose.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"
#include "sosvr/core/scenes/scene.hpp"
#include "sosvr/hmd/optics/viewer_profile.hpp"

namespace sosvr::hmd {

struct PanelTruth {
  ColorImage color;                 ///< linear, the panel's size, row 0 at its top (as a predistorted screen reads back)
  DepthImage distance;              ///< the green ray's hit distance at each pixel centre (+∞ for the background)
  std::vector<std::uint8_t> shown;  ///< 1 where every channel's direction lies inside its eye buffer
};

/// The panel seen from the eyes at `eyes` (left, right) through `profile`; `options.samplesPerAxis` n gives n×n
/// samples per pixel.
PanelTruth tracePanelTruth(const Scene& scene, const ViewerProfile& profile, const std::array<Pose, 2>& eyes,
                           const TraceOptions& options = {});

}  // namespace sosvr::hmd
