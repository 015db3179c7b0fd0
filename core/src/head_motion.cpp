#include "sosvr/core/head_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/error.hpp"
#include "sosvr/core/viewpoints.hpp"

namespace sosvr {

namespace {

double p90(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(0.9 * static_cast<double>(v.size()))) - 1)];
}

// x'' + 2ωx' + ω²x = √(4ω³)·σ·ξ(t): stationary standard deviation σ, correlation time about 1/ω.
class SmoothProcess {
 public:
  SmoothProcess(double sigma, double omega) : sigma_(sigma), omega_(omega) {}
  double step(double dt, std::mt19937_64& rng) {
    const double noise = std::normal_distribution<double>(0.0, 1.0)(rng) * std::sqrt(4.0 * omega_ * omega_ * omega_ / dt) * sigma_;
    velocity_ += dt * (noise - 2.0 * omega_ * velocity_ - omega_ * omega_ * value_);
    value_ += dt * velocity_;
    return value_;
  }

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
  s.horizontalP90 = p90(s.horizontal);
  std::vector<double> absVertical;
  for (double y : s.vertical) absVertical.push_back(std::abs(y));
  s.verticalP90 = p90(absVertical);
  return s;
}

std::vector<TrajectorySample> synthesizeHeadMotion(double seconds, std::uint64_t seed) {
  if (!(seconds > 0.0) || !std::isfinite(seconds)) throw Error("head motion length must be a positive number of seconds");
  constexpr double kRate = 90.0, kOmega = 1.0 / 1.5;
  // Per-axis σ for the paper's bounds: a 2-D Gaussian's radius is Rayleigh, P(r < 0.30) = 0.9 ⇒ σ = 0.30/√(2 ln 10);
  // |y| < 0.085 for 90% ⇒ σ = 0.085/1.645.
  const double sigmaH = kHead90HorizontalP90 / std::sqrt(2.0 * std::log(10.0));
  const double sigmaV = kHead90VerticalP90 / 1.6448536269514722;
  const double degree = std::numbers::pi / 180.0;
  SmoothProcess x(sigmaH, kOmega), z(sigmaH, kOmega), y(sigmaV, kOmega);
  SmoothProcess yaw(35 * degree, kOmega), pitch(10 * degree, kOmega), roll(3 * degree, kOmega);
  std::mt19937_64 rng(seed);
  const double dt = 1.0 / kRate;
  // Sub-steps keep the Euler integration of the stiff-free process within 1% of its stationary variance.
  constexpr int kSubsteps = 8;
  std::vector<TrajectorySample> out;
  const int frames = static_cast<int>(std::round(seconds * kRate));
  for (int k = 0; k < frames; ++k) {
    TrajectorySample s;
    s.t = k * dt;
    double px = 0, py = 0, pz = 0, a = 0, b = 0, c = 0;
    for (int i = 0; i < kSubsteps && k > 0; ++i) {
      px = x.step(dt / kSubsteps, rng), py = y.step(dt / kSubsteps, rng), pz = z.step(dt / kSubsteps, rng);
      a = yaw.step(dt / kSubsteps, rng), b = pitch.step(dt / kSubsteps, rng), c = roll.step(dt / kSubsteps, rng);
    }
    s.pose.position = {px, py, pz};
    s.pose.orientation = glm::angleAxis(a, glm::dvec3(0, 1, 0)) * glm::angleAxis(b, glm::dvec3(1, 0, 0)) * glm::angleAxis(c, glm::dvec3(0, 0, 1));
    out.push_back(s);
  }
  return out;
}

}  // namespace sosvr
