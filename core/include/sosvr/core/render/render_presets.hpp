#pragma once
// Named points of the measured speed/accuracy front (`sosvr bench` prints their rows; README "Speed" has the
// numbers): `quality` supersamples the paper's algorithm (offline renders, and analyze's reference where a dataset has no
// truth), `balanced` and `fast` trade accuracy for time.
#include <span>
#include <string_view>

#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

struct RenderPreset {
  std::string_view name;
  std::string_view summary;
  RenderSettings settings;
};

/// quality, balanced, fast: in that order.
std::span<const RenderPreset> renderPresets();
/// The preset of that name; throws sosvr::Error listing the names otherwise.
const RenderPreset& renderPreset(std::string_view name);

}  // namespace sosvr
