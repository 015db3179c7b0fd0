#pragma once
// One rendered view against its ground truth, in every colour metric sosvr reports: PSNR and SSIM on display values,
// IV-PSNR on Y'CbCr, and PSNR split at object boundaries (edge PSNR over the pixels within 2 px of a depth
// discontinuity of the truth, interior PSNR over the rest). `sosvr eval` and `render --gt` both use it.
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/scenes/ray_tracer.hpp"

namespace sosvr {

/// The colour fields of ViewQuality (the hole and distance fields are the renderer's to fill).
ViewQuality colorQuality(const ColorImage& rendered, const EyeView& truth);

/// The same over the pixels `shown` marks (1: scored), as on a headset's panel, where the rest is black by design:
/// PSNR, IV-PSNR (its matches searched among all pixels) and edge and interior PSNR; SSIM is NAN (its windows would
/// straddle the border of what is shown).
ViewQuality shownQuality(const ColorImage& rendered, const EyeView& truth, const std::vector<std::uint8_t>& shown);

}  // namespace sosvr
