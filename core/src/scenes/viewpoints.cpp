#include "sosvr/core/scenes/viewpoints.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "sosvr/core/error.hpp"

namespace sosvr {

ViewpointRegion parseViewpointRegion(std::string_view name) {
  if (name == "volume") return ViewpointRegion::Volume;
  if (name == "head90") return ViewpointRegion::Head90;
  throw Error("unknown viewpoint region '" + std::string(name) + "' (expected volume or head90)");
}

std::vector<Pose> randomViewpoints(int count, std::uint64_t seed, const SosParams& params, ViewpointRegion region) {
  constexpr double kPi = std::numbers::pi;
  std::mt19937_64 engine(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine); };
  // Rayleigh σ with P(r < 0.30) = 0.9: 1 − exp(−r²/2σ²) = 0.9. Normal σ with P(|y| < 0.085) = 0.9: 0.085 / 1.6449.
  const double sigmaHorizontal = kHead90HorizontalP90 / std::sqrt(2.0 * std::log(10.0));
  const double sigmaVertical = kHead90VerticalP90 / 1.6448536269514722;
  std::vector<Pose> poses;
  poses.reserve(static_cast<size_t>(std::max(count, 0)));
  for (int k = 0; k < count; ++k) {
    Pose p;
    const double a = uniform(-kPi, kPi);
    double r = 0.0, y = 0.0;
    if (region == ViewpointRegion::Volume) {
      r = params.radius * std::sqrt(uniform(0.0, 1.0));  // uniform over the disc
      y = uniform(-params.halfHeight, params.halfHeight);
    } else {
      r = sigmaHorizontal * std::sqrt(-2.0 * std::log(1.0 - uniform(0.0, 1.0)));
      y = std::normal_distribution<double>(0.0, sigmaVertical)(engine);
    }
    p.position = {r * std::sin(a), y, -r * std::cos(a)};
    // View direction uniform on the sphere (yaw, then pitch = asin of a uniform), a little roll like a real head.
    const double yaw = uniform(-kPi, kPi), pitch = std::asin(uniform(-1.0, 1.0)), roll = uniform(-0.2, 0.2);
    p.orientation = glm::angleAxis(yaw, glm::dvec3(0, 1, 0)) * glm::angleAxis(pitch, glm::dvec3(1, 0, 0)) *
                    glm::angleAxis(roll, glm::dvec3(0, 0, 1));
    poses.push_back(p);
  }
  return poses;
}

}  // namespace sosvr
