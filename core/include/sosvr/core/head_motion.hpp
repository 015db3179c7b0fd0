#pragma once
// Head-motion statistics of the paper's Fig. 4 (horizontal displacement magnitude, vertical translation, and the
// bounds holding 90% of samples) and a seeded synthetic seated-viewer generator calibrated to them.
#include <cstdint>
#include <vector>

#include "sosvr/core/trajectory.hpp"

namespace sosvr {

struct HeadStats {
  double horizontalP90 = 0.0;  ///< meters: 90% of samples lie within this radius of the origin, horizontally
  double verticalP90 = 0.0;    ///< meters: 90% of samples have |y| at most this
  int samples = 0;
  std::vector<double> horizontal;  ///< per sample √(x² + z²)
  std::vector<double> vertical;    ///< per sample y
};

/// Over all samples of all trajectories (each already starting at the origin, as the study resets position per
/// stimulus). Throws sosvr::Error when there are no samples.
HeadStats headStats(const std::vector<std::vector<TrajectorySample>>& trajectories);

/// 90 Hz positions from a critically damped second-order process per axis (smooth velocity, a 1.5 s correlation),
/// scaled so that the stationary 90% bounds are the paper's 0.30 m horizontally and ±0.085 m vertically; yaw, pitch
/// and roll from the same process with 35°, 10° and 3° standard deviations. Starts at rest at the origin.
std::vector<TrajectorySample> synthesizeHeadMotion(double seconds, std::uint64_t seed);

}  // namespace sosvr
