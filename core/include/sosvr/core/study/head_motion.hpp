#pragma once
// Head-motion statistics of the paper's Fig. 4 (horizontal displacement magnitude, vertical translation, and the
// bounds holding 90% of samples) and a seeded synthetic seated-viewer generator calibrated to them.
#include <cstdint>
#include <vector>

#include "sosvr/core/data/trajectory.hpp"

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

/// 90 Hz head motion from a critically damped second-order process per axis (smooth velocity, a 1.5 s correlation),
/// started in its stationary state; yaw, pitch and roll from the same process with 35°, 10° and 3° standard
/// deviations. Calibrated to the paper's protocol, which is how its Fig. 4 was measured: cut into 10 s stimuli with
/// the position reset to the origin at each start (orientation kept), 90% of the samples lie within 0.30 m
/// horizontally and ±0.085 m vertically. `resetEverySeconds` = 10 writes it that way (a jump back to the origin
/// every 10 s, as a session records it); 0 writes the continuous motion relative to its start (what a session
/// replays: runStudySession then resets it per stimulus itself).
std::vector<TrajectorySample> synthesizeHeadMotion(double seconds, std::uint64_t seed, double resetEverySeconds = 0.0);

/// The per-axis stationary standard deviation σ for which a process with correlation ρ(τ) = (1 + ωτ)·e^(−ωτ),
/// sampled at 90 Hz and reset every `stimulusSeconds`, has its `fraction` quantile of |displacement| at `bound`:
/// horizontally (two axes, a Rayleigh radius per τ) or vertically (one axis). Solved by bisection over the exact
/// mixture of the per-τ distributions, displacement variance 2σ²(1 − ρ(τ)).
double calibratedHeadSigma(double bound, double fraction, double stimulusSeconds, double omega, bool horizontal);

}  // namespace sosvr
