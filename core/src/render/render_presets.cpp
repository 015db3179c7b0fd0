#include "sosvr/core/render/render_presets.hpp"

#include <array>
#include <string>
#include <utility>

#include "sosvr/core/error.hpp"
#include "sosvr/core/render/knob_table.hpp"

namespace sosvr {

namespace {

// Each preset is a row of knob values over the defaults, named as in the knob table.
// Quality is the paper's algorithm supersampled 3x per axis (silhouette pixels blend foreground and background by
// coverage; the rest keep their centre, the odd factor putting a rendered sample there) plus the footprint-aware
// lookup, which changes no pixel where an eye pixel covers under two texels and removes the lookup's aliasing where
// it covers more. The largest splat is three times the default's too, since a splat's size in binned pixels grows
// with the factor: capped at 16, a 2048x1024 SOS at 1344x1600 left 2.7% of the pixels holes and lost 0.4 dB.
// The view-dependent blend is softer (beta 19 instead of 25 per metre): the four hypotheses resample the scene at
// different points, and averaging them more evens that out. Measured (eval --all, 300 viewpoints, against the
// default): beta 25 +0.45 dB mean, 16 +0.61 but room's IV-PSNR -0.06, 19 +0.55 with every scene up on every metric
// but room's IV-PSNR (-0.02); 12 +0.68 with room's IV-PSNR -0.13 (blur that a sub-pixel search does not forgive).
// Holes are filled from the background (at ×3 a pixel whose centre is a hole stays one, so more of the holes lie
// beside an occluder than at ×1): with beta 12 at 300 viewpoints study gains 0.25 dB and outdoor 0.16 over the
// weighted fill, the other scenes within 0.02 (at ×1 study gains 0.08 and the rest within 0.01).
// sosvr eval --all --viewpoints 1200: see README "Accuracy"; nine times the default's pixels.
constexpr std::pair<std::string_view, std::string_view> kQuality[] = {
    {"footprint", "trilinear"}, {"eye_scale", "3"}, {"max_point_size", "48"}, {"beta", "19"}, {"hole_fill_from", "background"}};
// Balanced is the cheapest point of the measured front at 28 dB or more (sosvr bench --quick: 9.5-12.3x the floor
// in three runs, 28.04 dB): the splat downsampled away from depth edges and at every texel at them.
constexpr std::pair<std::string_view, std::string_view> kBalanced[] = {
    {"binning", "integer"}, {"depth_downsample", "2"}, {"edge_density", "full"}, {"filter", "bilinear"}, {"eye_scale", "0.75"}};
// Fast is the fastest point of the measured front at 24 dB or more (sosvr bench --quick: 2.9-3.5x the floor, 24.4 dB).
constexpr std::pair<std::string_view, std::string_view> kFast[] = {
    {"binning", "integer"}, {"depth_downsample", "4"}, {"closing_radius", "1"}, {"filter", "nearest"}, {"eye_scale", "0.35"}};

}  // namespace

std::span<const RenderPreset> renderPresets() {
  static const std::array<RenderPreset, 3> presets = {{
      {"quality", "the paper's algorithm supersampled 3x (largest splat 48), with the footprint-aware lookup, a softer blend (beta 19) and holes filled from the background",
       knobsFromPairs(kQuality)},
      {"balanced", "integer binning, depth/2 with full edges, bilinear lookup, eye scale 0.75", knobsFromPairs(kBalanced)},
      {"fast", "integer binning, depth/4, closing 1, nearest lookup, eye scale 0.35", knobsFromPairs(kFast)},
  }};
  return presets;
}

const RenderPreset& renderPreset(std::string_view name) {
  for (const auto& p : renderPresets())
    if (p.name == name) return p;
  throw Error("unknown preset '" + std::string(name) + "' (expected quality, balanced or fast)");
}

}  // namespace sosvr
