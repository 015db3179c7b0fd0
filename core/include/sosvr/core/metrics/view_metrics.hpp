#pragma once
// The metrics view synthesis for immersive video is reported in, on 8-bit Y'CbCr (yuv_image.hpp), implemented from the
// published methods as ../shared/data/metrics/README.md describes them (that folder's reference values are the test
// oracle): PSNR per plane, WS-PSNR for equirectangular images (cos-latitude row weights), and IV-PSNR (MPEG's metric
// for synthesized views: each pixel matched within a 5×5 window, a global colour offset forgiven, both directions).
// Peak 255; combined values weigh Y, Cb, Cr 4:1:1 in dB.
#include <cstdint>
#include <vector>

#include "sosvr/core/data/yuv_image.hpp"

namespace sosvr {

struct PlaneScores {
  double y = 0.0, cb = 0.0, cr = 0.0;
  double combined() const { return (4.0 * y + cb + cr) / 6.0; }
};

/// PSNR per plane (a plane identical in both counts its squared error as 1, as the reference tool does).
PlaneScores planePsnr(const YuvImage& reference, const YuvImage& test);
/// WS-PSNR per plane: each row's squared error weighed by cos of its latitude (rows span 180°).
PlaneScores wsPsnr(const YuvImage& reference, const YuvImage& test);

/// IV-PSNR (dB): the smaller of reference→test and test→reference. `erp`: each row's squared error weighed by cos of
/// its latitude without renormalising, as the reference tool does with -erp (about 2 dB above the plain value).
/// `mask` (one byte per pixel, row-major): only its pixels are scored and shift the colour offset (a headset panel's
/// shown pixels); their matches are searched among all pixels.
double ivPsnr(const YuvImage& reference, const YuvImage& test, bool erp = false, const std::vector<std::uint8_t>* mask = nullptr);

/// The global colour offset IV-PSNR forgives, per plane: mean(test − reference) rounded (ties to even) and clipped to
/// ±3 (1% of 255, rounded).
std::array<int, 3> globalColorShift(const YuvImage& reference, const YuvImage& test);

}  // namespace sosvr
