#include "sosvr/core/render_presets.hpp"

#include <array>
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr {

namespace {

RenderSettings balancedSettings() {
  RenderSettings s;
  s.binning = Binning::Integer;
  s.filter = LookupFilter::Bilinear;
  s.eyeScale = 0.75;
  return s;
}

RenderSettings fastSettings() {
  RenderSettings s;
  s.binning = Binning::Integer;
  s.depthDownsample = 2;
  s.closingRadius = 1;
  s.filter = LookupFilter::Bilinear;
  s.eyeScale = 0.5;
  return s;
}

const std::array<RenderPreset, 3> kPresets = {{
    {"quality", "the paper's algorithm", RenderSettings{}},
    {"balanced", "integer binning, bilinear lookup, eye scale 0.75", balancedSettings()},
    {"fast", "integer binning, depth/2, closing 1, bilinear lookup, eye scale 0.5", fastSettings()},
}};

}  // namespace

std::span<const RenderPreset> renderPresets() { return kPresets; }

const RenderPreset& renderPreset(std::string_view name) {
  for (const auto& p : kPresets)
    if (p.name == name) return p;
  throw Error("unknown preset '" + std::string(name) + "' (expected quality, balanced or fast)");
}

}  // namespace sosvr
