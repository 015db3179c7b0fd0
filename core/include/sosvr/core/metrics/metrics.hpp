#pragma once
// Image quality against ground truth. Both metrics are computed on display values: linear colour clamped to [0, 1]
// and sRGB-encoded, as a viewer sees it (an error in the shadows counts as much as one in the highlights).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sosvr/core/data/image.hpp"

namespace sosvr {

/// PSNR in dB over all RGB samples of the sRGB-encoded images (peak 1), through OpenImageIO's ImageBufAlgo::compare.
/// +∞ for identical images. `mask`, when given, excludes pixels where it is non-zero.
double psnr(const ColorImage& a, const ColorImage& b, const std::vector<std::uint8_t>* mask = nullptr);

/// Mean SSIM (Wang et al. 2004: 11×11 Gaussian window, σ = 1.5, K1 = 0.01, K2 = 0.03) on the sRGB-encoded luma
/// (Rec. 709 weights).
double ssim(const ColorImage& a, const ColorImage& b);
/// 1 for the pixels within `radius` pixels (square) of a depth discontinuity of `truth`: 4-neighbours whose distances
/// differ by more than `relative` of the nearer, or of which one is infinite. Object boundaries, where the
/// renderer's artifacts live (edge PSNR is PSNR over them).
std::vector<std::uint8_t> depthEdgeMask(const DepthImage& truth, int radius = 2, double relative = 0.05);
/// SSIM of two single-channel fields of w×h values in [0, 1] (the same Gaussian window as ssim above).
double ssimOfPlanes(const std::vector<double>& x, const std::vector<double>& y, int w, int h);

/// Where two images differ: the mean absolute difference of the sRGB-encoded channels, times `gain`, in a black →
/// red → yellow → white ramp (so a 1/gain difference is white).
ColorImage errorMap(const ColorImage& a, const ColorImage& b, double gain = 4.0);

/// How a rendered distance image agrees with the true one (both Euclidean distances from the eye, +∞ allowed).
struct DistanceAgreement {
  std::vector<float> relativeErrors;  ///< |d − d_true| / d_true at each pixel where both are finite
  size_t farFieldMismatches = 0;      ///< pixels where exactly one of the two is infinite
  size_t pixels = 0;                  ///< pixels compared (those not skipped)
};

/// Compares per pixel of `rendered`; `truth` may have another size (an eye-scaled render): each rendered pixel takes
/// the truth pixel under its centre. Pixels where `skip` is non-zero (holes, say) are left out.
DistanceAgreement compareDistances(const DepthImage& rendered, const DepthImage& truth,
                                   const std::vector<std::uint8_t>* skip = nullptr);

}  // namespace sosvr
