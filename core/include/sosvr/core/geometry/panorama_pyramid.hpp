#pragma once
// The coarser levels of a colour panorama for footprint-aware lookup (a mip chain, GLES 3.0 sizes: level L is
// max(1, size >> L) per axis, down to 1 x 1). Each texel is the mean of the 2 x 2 texels under it, in linear light (the
// panoramas hold linear colour; averaging sRGB codes would darken every edge).
#include <vector>

#include "sosvr/core/data/image.hpp"

namespace sosvr {

/// Levels 1 … N of `base` (level 0 itself is not copied). Where a level's width or height is odd, its last column or
/// row has no partner and is dropped (as glGenerateMipmap's box filter).
std::vector<ColorImage> coarserLevels(const ColorImage& base);

/// The number of levels of a full chain over width x height, base included: floor(log2(max(w, h))) + 1.
int levelCount(int width, int height);

}  // namespace sosvr
