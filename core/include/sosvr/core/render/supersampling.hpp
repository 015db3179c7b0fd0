#pragma once
// Supersampling (eye scale 2, 3 or 4): the eye is rendered at that many times the output per axis and reduced, pixel
// by pixel: where the merged distances under an output pixel spread by more than the depth tolerance (a silhouette,
// or geometry beside the far field) the pixel is the box average of its footprint, foreground and background blended
// by coverage as a camera's pixel blends them; elsewhere it keeps its centre (the centre texel for an odd factor,
// Catmull-Rom between the four around it for an even one), as the unscaled renderer samples it, because the
// panoramas are prefiltered already and a box would blur their texture again. The GLES twin is resolve_supersampled.frag.
#include "sosvr/core/data/image.hpp"
#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

/// The factor settings supersample by (their eye scale when above 1), or 1.
int supersamplingFactor(const RenderSettings& settings);

/// Reduces a supersampled eye (colour in linear light and merged distance, +∞ for none, both `factor` times the
/// output per axis) to the output size. Throws sosvr::Error when the sizes are not a whole multiple of `factor`.
ColorImage reduceSupersampled(const ColorImage& color, const DepthImage& distance, int factor, double depthTolerance);

}  // namespace sosvr
