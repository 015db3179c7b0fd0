#pragma once
// Step 3 of the pipeline on the CPU: push-pull hole filling (the GLES twin is hole_push.frag, hole_pull.frag and
// hole_composite.frag). From all covered pixels, each weighted by its distance so that the fill leans on the
// background, or from the background alone: each level of the pyramid keeps only its farthest surface.
#include <cstdint>
#include <vector>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

/// With HoleFillFrom::Background, texels within this fraction of the farthest distance among those a push or a
/// pull combines are the same surface (a surface's distance varies far less than that across a pyramid texel;
/// measured on study, 2% and 30% fill alike). The shaders take it as uLayerTolerance.
inline constexpr double kHoleFillLayerTolerance = 0.1;

/// Fills the pixels `holes` marks (1) in place from the others; all three at one size. All: weighted by
/// 1 + min(distance, 100 m). Background: from the farthest surface at each level (distances positive, +inf far).
void fillHoles(ColorImage& color, const std::vector<std::uint8_t>& holes, const DepthImage& distance, HoleFillFrom from);

}  // namespace sosvr
