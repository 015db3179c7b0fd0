#include "sosvr/core/geometry/panorama_grid.hpp"

#include <cmath>
#include <numbers>

namespace sosvr {

namespace {
constexpr double kPi = std::numbers::pi;
}

double PanoramaGrid::azimuth(double x) const { return 2.0 * kPi * x / width - kPi; }

double PanoramaGrid::elevation(double y) const { return kPi / 2.0 - kPi * y / height; }

double PanoramaGrid::columnOf(double theta) const {
  double x = (wrapAzimuth(theta) + kPi) / (2.0 * kPi) * width;
  // Rounding can land exactly on w for θ just below π; that column is column 0 across the seam.
  if (x >= width) x -= width;
  return x;
}

double PanoramaGrid::rowOf(double phi) const { return (kPi / 2.0 - phi) / kPi * height; }

glm::dvec3 rayDirection(double theta, double phi) {
  const double c = std::cos(phi);
  return {c * std::sin(theta), std::sin(phi), -c * std::cos(theta)};
}

glm::dvec3 horizontalRight(double theta) { return {std::cos(theta), 0.0, std::sin(theta)}; }

double wrapAzimuth(double theta) {
  double t = std::fmod(theta + kPi, 2.0 * kPi);
  if (t < 0.0) t += 2.0 * kPi;
  return t - kPi;
}

}  // namespace sosvr
