#pragma once
// Points of the knob space measured on given views: frame time and PSNR against each view's truth, and the cheapest
// point that stays within a loss of the paper default's quality (`sosvr analyze`).
#include <functional>
#include <vector>

#include "sosvr/core/data/image.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/knob_sweep.hpp"
#include "sosvr/gles/sos_renderer.hpp"

namespace sosvr::gles {

struct MeasuredKnobPoint {
  KnobPoint point;
  double frameMs = 0.0;  ///< median of one eye's frame time over the views, each rendered twice after a warm-up
  double psnr = 0.0;     ///< mean over the views, dB
  double farTileFraction = 0.0;  ///< of the splat's tiles, resolved by direction alone (far field) instead of splatted
};

/// Renders every point at every eye (`truths[i]` is eye i's linear colour); `progress` gets the finished fraction.
std::vector<MeasuredKnobPoint> measureKnobPoints(SosRenderer& renderer, const std::vector<EyeCamera>& eyes,
                                                 const std::vector<ColorImage>& truths, const std::vector<KnobPoint>& points,
                                                 const std::function<void(double)>& progress = {});

/// The measurements of several frames of a sequence combined (each element one frame's, the same points in the same
/// order), so that the worst frame decides: per point the mean frame time and far-tile share, and as PSNR the first point's mean PSNR
/// less the point's largest loss against the first point in any frame (what cheapestWithin compares).
std::vector<MeasuredKnobPoint> worstOverFrames(const std::vector<std::vector<MeasuredKnobPoint>>& frames);

/// The colour levels a sweep reads: the mip chain where any point's footprint lookup needs it.
ColorLevels colorLevelsFor(const std::vector<KnobPoint>& points);

/// The fastest point whose PSNR is at most `maxLossDb` below the first point's (the reference, the paper default).
const MeasuredKnobPoint& cheapestWithin(const std::vector<MeasuredKnobPoint>& measured, double maxLossDb);

}  // namespace sosvr::gles
