#pragma once
// The bounds a GL driver's renderer output is held to, shared by the GL tests and `sosvr selftest` (one set, so that
// a device passes the self-test exactly when it would pass the suite's checks). The sizes are the suite's: 512x256
// panoramas and 128x128 eyes over 90 degrees sample the sphere equally densely, so resampling, not resolution, is
// measured.
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>

#include "sosvr/core/data/image.hpp"

namespace sosvr::gles::conformance {

inline constexpr int kPanoramaWidth = 512;  // height half of it
inline constexpr int kEyeSize = 128;
inline constexpr double kEyeFovDegrees = 90.0;

// GL against the double-precision CPU reference: the same algorithm, differing by float32 against double in the
// geometry (1e-3 px, GlslGeometry) and by the drivers' point rasterization, which moves a splat edge by a pixel where
// a projected position lands within rounding (a driver's sub-pixel precision) of a pixel boundary. Measured 45-59 dB
// over every scene on llvmpipe; bound 40 dB, far above the 25-35 dB at which the algorithm's own error sits.
inline constexpr double kGlVersusReferenceDb = 40.0;
// Merged distances agree to 0.1% of the distance for all but a few edge pixels: at least 98% of the finite ones.
inline constexpr double kDistanceRelativeTolerance = 1e-3;
inline constexpr double kDistanceAgreement = 0.98;

/// The fraction of `reference`'s finite distances that `rendered` matches within kDistanceRelativeTolerance.
inline double distanceAgreement(const DepthImage& rendered, const DepthImage& reference) {
  std::size_t agree = 0, finite = 0;
  for (std::size_t i = 0; i < reference.values.size(); ++i) {
    const float d = reference.values[i];
    if (!(d < std::numeric_limits<float>::infinity())) continue;
    ++finite;
    agree += std::abs(rendered.values[i] - d) < static_cast<float>(kDistanceRelativeTolerance) * d;
  }
  return finite == 0 ? 1.0 : static_cast<double>(agree) / static_cast<double>(finite);
}
// The hole fraction (before filling) matches the reference's to 0.2 percentage points.
inline constexpr double kHoleFractionTolerance = 0.002;

// Against ray-traced truth (2x2 supersampled) from 4 random views in the viewing volume (seed 11): the mean PSNR per
// scene, measured minus 1.5 dB; scenes with fine texture near the horizon (specular's checker floor, study's stars)
// sit lowest.
inline constexpr int kTruthViews = 4;
inline constexpr unsigned kTruthSeed = 11;
inline const std::map<std::string, double>& minMeanTruthPsnr() {
  static const std::map<std::string, double> bounds = {{"study", 18.5}, {"specular", 19.0}, {"room", 30.0},
                                                       {"outdoor", 27.0}, {"corridor", 30.0}, {"thin", 20.5}};
  return bounds;
}
// Mean hole fraction over those views. The paper's figure is under 0.1% of pixels; objects close to the rig with gaps
// narrower than its 40 cm (study's cubes, outdoor's tree crowns, thin's poles) hide what lies behind a gap from all
// four panoramas: missing data, not a rendering fault. Bounds twice `sosvr eval --all --viewpoints 1200`'s means.
inline double maxMeanTruthHoles(const std::string& scene) {
  static const std::map<std::string, double> bounds = {{"study", 0.016}, {"outdoor", 0.006}, {"thin", 0.0032}};
  const auto it = bounds.find(scene);
  return it == bounds.end() ? 0.001 : it->second;
}

}  // namespace sosvr::gles::conformance
