#pragma once
// Step 3 of the pipeline on the CPU: push-pull hole filling, each covered pixel weighted by its distance so that the
// fill leans on the background (the GLES twin is hole_push.frag, hole_pull.frag and hole_composite.frag).
#include <cstdint>
#include <vector>

#include "sosvr/core/data/image.hpp"

namespace sosvr {

/// Fills the pixels `holes` marks (1) in place from the others, weighted by 1 + min(distance, 100 m); all three at
/// one size.
void fillHoles(ColorImage& color, const std::vector<std::uint8_t>& holes, const DepthImage& distance);

}  // namespace sosvr
