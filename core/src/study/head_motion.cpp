#include "sosvr/core/study/head_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/error.hpp"
#include "sosvr/core/metrics/quality_summary.hpp"
#include "sosvr/core/scenes/viewpoints.hpp"
#include "sosvr/core/study/study.hpp"

namespace sosvr {

namespace {


// x'' + 2ωx' + ω²x = √(4ω³)·σ·ξ(t): stationary standard deviation σ, velocity deviation ωσ, correlation
// (1 + ωτ)·e^(−ωτ). Starts in its stationary state, so that every stimulus cut from it is alike.
class SmoothProcess {
 public:
  SmoothProcess(double sigma, double omega, std::mt19937_64& rng) : sigma_(sigma), omega_(omega) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    value_ = gauss(rng) * sigma;
    velocity_ = gauss(rng) * sigma * omega;
  }
  void step(double dt, std::mt19937_64& rng) {
    const double noise = std::normal_distribution<double>(0.0, 1.0)(rng) * std::sqrt(4.0 * omega_ * omega_ * omega_ / dt) * sigma_;
    velocity_ += dt * (noise - 2.0 * omega_ * velocity_ - omega_ * omega_ * value_);
    value_ += dt * velocity_;
  }
  double value() const { return value_; }

 private:
  double sigma_, omega_;
  double value_ = 0.0, velocity_ = 0.0;
};

}  // namespace

HeadStats headStats(const std::vector<std::vector<TrajectorySample>>& trajectories) {
  HeadStats s;
  for (const auto& t : trajectories)
    for (const auto& sample : t) {
      s.horizontal.push_back(std::hypot(sample.pose.position.x, sample.pose.position.z));
      s.vertical.push_back(sample.pose.position.y);
    }
  if (s.horizontal.empty()) throw Error("head statistics need at least one trajectory sample");
  s.samples = static_cast<int>(s.horizontal.size());
  s.horizontalP90 = percentileNearestRank(s.horizontal, 0.9);
  std::vector<double> absVertical;
  for (double y : s.vertical) absVertical.push_back(std::abs(y));
  s.verticalP90 = percentileNearestRank(absVertical, 0.9);
  return s;
}

double calibratedHeadSigma(double bound, double fraction, double stimulusSeconds, double omega, bool horizontal) {
  const int samples = std::max(1, static_cast<int>(std::lround(stimulusSeconds * 90.0)));
  // The share of samples within `bound` for a given σ: the mean over the stimulus of each instant's probability.
  const auto within = [&](double sigma) {
    double sum = 0.0;
    for (int f = 0; f < samples; ++f) {
      const double tau = f / 90.0;
      const double variance = 2.0 * sigma * sigma * (1.0 - (1.0 + omega * tau) * std::exp(-omega * tau));
      if (variance <= 0.0) {
        sum += 1.0;
        continue;
      }
      sum += horizontal ? 1.0 - std::exp(-bound * bound / (2.0 * variance)) : std::erf(bound / std::sqrt(2.0 * variance));
    }
    return sum / samples;
  };
  double lo = 1e-6, hi = 10.0;
  for (int i = 0; i < 64; ++i) {
    const double mid = 0.5 * (lo + hi);
    (within(mid) > fraction ? lo : hi) = mid;  // larger σ, fewer samples within the bound
  }
  return 0.5 * (lo + hi);
}

std::vector<TrajectorySample> synthesizeHeadMotion(double seconds, std::uint64_t seed, double resetEverySeconds) {
  if (!(seconds > 0.0) || !std::isfinite(seconds)) throw Error("head motion length must be a positive number of seconds");
  if (!(resetEverySeconds >= 0.0) || !std::isfinite(resetEverySeconds)) throw Error("head motion reset interval must be 0 or positive");
  constexpr double kRate = 90.0, kOmega = 1.0 / 1.5;
  const double sigmaH = calibratedHeadSigma(kHead90HorizontalP90, 0.9, kStimulusSeconds, kOmega, true);
  const double sigmaV = calibratedHeadSigma(kHead90VerticalP90, 0.9, kStimulusSeconds, kOmega, false);
  const double degree = std::numbers::pi / 180.0;
  std::mt19937_64 rng(seed);
  SmoothProcess x(sigmaH, kOmega, rng), z(sigmaH, kOmega, rng), y(sigmaV, kOmega, rng);
  SmoothProcess yaw(35 * degree, kOmega, rng), pitch(10 * degree, kOmega, rng), roll(3 * degree, kOmega, rng);
  const double dt = 1.0 / kRate;
  // Sub-steps keep the Euler integration within 1% of the process's stationary variance.
  constexpr int kSubsteps = 8;
  const int framesPerReset = resetEverySeconds > 0.0 ? static_cast<int>(std::lround(resetEverySeconds * kRate)) : 0;
  std::vector<TrajectorySample> out;
  const int frames = static_cast<int>(std::round(seconds * kRate));
  glm::dvec3 origin(x.value(), y.value(), z.value());
  const glm::dquat heading0 = glm::angleAxis(yaw.value(), glm::dvec3(0, 1, 0));
  for (int k = 0; k < frames; ++k) {
    if (k > 0)
      for (int i = 0; i < kSubsteps; ++i) {
        x.step(dt / kSubsteps, rng), y.step(dt / kSubsteps, rng), z.step(dt / kSubsteps, rng);
        yaw.step(dt / kSubsteps, rng), pitch.step(dt / kSubsteps, rng), roll.step(dt / kSubsteps, rng);
      }
    const glm::dvec3 position(x.value(), y.value(), z.value());
    if (framesPerReset > 0 && k % framesPerReset == 0) origin = position;
    TrajectorySample s;
    s.t = k * dt;
    s.pose.position = position - origin;
    // Orientation relative to the first heading, so that the motion starts looking forward (−z).
    s.pose.orientation = glm::inverse(heading0) * glm::angleAxis(yaw.value(), glm::dvec3(0, 1, 0)) *
                         glm::angleAxis(pitch.value(), glm::dvec3(1, 0, 0)) * glm::angleAxis(roll.value(), glm::dvec3(0, 0, 1));
    out.push_back(s);
  }
  return out;
}

}  // namespace sosvr
