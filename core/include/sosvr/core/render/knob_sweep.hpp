#pragma once
// The points of the speed/accuracy space that `sosvr bench` measures and `sosvr analyze` chooses from: the default
// first, single knobs, the presets, and (unless quick) combinations, so that the measured front is dense.
#include <string>
#include <vector>

#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

struct KnobPoint {
  std::string name;
  RenderSettings settings;
  std::string preset;  ///< the preset's name where the point is one
};

/// The default (the paper's algorithm) first; presets by name; every point valid.
std::vector<KnobPoint> knobSweep(bool quick);

}  // namespace sosvr
