#pragma once
// Supersampling (eye scale 2, 3 or 4): the eye is rendered at that many times the output per axis and reduced, pixel
// by pixel, before its holes are filled. An output pixel whose centre (the centre texel for an odd factor, any of the
// four around it for an even one) is a hole stays one, and the hole fill runs at the output size, as for an unscaled
// eye (push-pull is not scale-invariant: at three times the pixels it spread the occluder's colour further into a
// disocclusion). Where the merged distances of two neighbouring covered texels under a pixel differ by more than
// kSilhouetteStep (a silhouette, or geometry beside the far field), or some of them are holes, the pixel is the box
// average of its covered texels, foreground and background blended by coverage as a camera's pixel blends them; elsewhere it
// keeps its centre (the centre texel for an odd factor, Catmull-Rom between the four around it for an even one, the
// box where a Catmull-Rom tap is a hole), as the unscaled renderer samples it, because the panoramas are prefiltered
// already and a box would blur their texture again. The GLES twin is resolve_supersampled.frag.
#include "sosvr/core/render/reference_renderer.hpp"
#include "sosvr/core/render/render_settings.hpp"

namespace sosvr {

/// The relative step between two neighbouring texels' distances that makes a silhouette. Not the merge's depth
/// tolerance (5%): the splat's distances are constant per panorama sample, so a surface seen at a grazing angle steps
/// by (sample angle) / tan(grazing angle) between neighbours, 17% at 2° for a 1024x512 SOS, and blending those steps
/// blurs its texture. Measured (eval --all, 300 viewpoints, quality against the default): at 5% specular's IV-PSNR
/// lost 0.21 dB on its aliased checker floor, at 25% 0.06 and at 50% nothing, while the overall mean gain fell from
/// +0.48 to +0.45 and +0.42 dB and the edge gain from +1.18 to +1.06 and +0.88.
inline constexpr double kSilhouetteStep = 0.25;

/// The factor settings supersample by (their eye scale when above 1), or 1.
int supersamplingFactor(const RenderSettings& settings);

/// Reduces a supersampled eye (colour in linear light, merged distance with +∞ for none, and holes, unfilled, all
/// `factor` times the output per axis) to the output size: colour, the nearest covered distance and the holes there,
/// which are then filled from `from` when `holeFill`. holeFraction stays the supersampled eye's. Throws sosvr::Error when the
/// sizes are not a whole multiple of `factor`.
RenderedEye reduceSupersampled(const RenderedEye& eye, int factor, bool holeFill, HoleFillFrom from = HoleFillFrom::All);

}  // namespace sosvr
