#include "sosvr/core/geometry/sos_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "sosvr/core/geometry/panorama_grid.hpp"

namespace sosvr {

namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

// q = P − (0, sλ, 0) rescaled so that |q| = 1 (w rescaled alike). The inverse is then scale-free: every length below is a
// true length times w, so a finite far point and a point at infinity (w = 0) go through the same arithmetic.
struct PlaneRelative {
  double qx, qz, h, horizontal2, w;
};

std::optional<PlaneRelative> relativeToPlane(const SosParams& params, PanoramaId id, const HomogeneousPoint& point) {
  if (!(point.w >= 0.0) || !std::isfinite(point.w)) return std::nullopt;
  const glm::dvec3 q = point.xyz - point.w * glm::dvec3(0.0, id.plane * params.halfHeight, 0.0);
  const double n = glm::length(q);
  if (!(n > 0.0) || !std::isfinite(n)) return std::nullopt;
  const glm::dvec3 u = q / n;
  return PlaneRelative{u.x, u.z, u.y, u.x * u.x + u.z * u.z, point.w / n};
}

// Completes the inverse once the (scaled) ray-origin radius r is known. The ray leaves A tangentially to the circle of
// radius r, so R² = r² + along² with along = d·cos φ, and h = d·sin φ. The ray's azimuth is that of the horizontal
// vector P − A, written as one atan2 of (R·sin(az − eα), R·cos(az − eα)) with sin α = r/R, cos α = along/R: no asin,
// whose slope blows up as α → 90° and whose GPU approximations are coarse.
std::optional<PanoramaSample> finish(const PlaneRelative& q, int eye, double r) {
  const double along2 = std::max(0.0, q.horizontal2 - r * r);
  const double along = std::sqrt(along2);
  const double distance = std::sqrt(along2 + q.h * q.h);
  if (!(distance > 0.0)) return std::nullopt;  // the point is a ray origin: no direction records it
  PanoramaSample s;
  s.elevation = std::atan2(q.h, along);
  s.azimuth = wrapAzimuth(std::atan2(q.qx * along + eye * q.qz * r, -q.qz * along + eye * q.qx * r));
  s.inverseDepth = q.w / distance;
  return s;
}

std::optional<PanoramaSample> inverseCosine(const SosParams& params, PanoramaId id, const PlaneRelative& q) {
  const double rho = params.radius * q.w;
  // cos²φ = c solves ρ²c² − Bc + R² = 0; the smaller root, written without cancellation.
  const double b = q.horizontal2 + rho * rho + q.h * q.h;
  const double denom = b + std::sqrt(std::max(0.0, b * b - 4.0 * rho * rho * q.horizontal2));
  // r = ρ√c = ρ·R·sqrt(2/denom).
  return finish(q, id.eye, rho * std::sqrt(q.horizontal2 * 2.0 / denom));
}

std::optional<PanoramaSample> inverseConstant(const SosParams& params, PanoramaId id, const PlaneRelative& q) {
  const double r = params.radius * q.w;
  if (q.horizontal2 < r * r) return std::nullopt;  // inside the ray-origin circle
  return finish(q, id.eye, r);
}

// Bisection on φ of g(φ) = sqrt(R² − r(φ)²)·sin φ − |h|·cos φ, which increases monotonically on [0, π/2] for any profile
// whose radius does not grow towards the poles.
std::optional<PanoramaSample> inverseBisection(const SosParams& params, PanoramaId id, const PlaneRelative& q) {
  double phi = 0.0;
  if (q.h != 0.0) {
    const double absH = std::abs(q.h);
    auto g = [&](double p) {
      const double r = params.rayOriginRadius(p) * q.w;
      return std::sqrt(std::max(0.0, q.horizontal2 - r * r)) * std::sin(p) - absH * std::cos(p);
    };
    double lo = 0.0, hi = kHalfPi;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (g(mid) < 0.0 ? lo : hi) = mid;
    }
    phi = std::copysign(0.5 * (lo + hi), q.h);
  }
  const double r = params.rayOriginRadius(phi) * q.w;
  if (q.horizontal2 < r * r * (1.0 - 1e-9)) return std::nullopt;  // no ray of this panorama reaches the point
  return finish(q, id.eye, std::min(r, std::sqrt(q.horizontal2)));
}

}  // namespace

std::string_view panoramaName(PanoramaId id) {
  if (id.plane > 0) return id.eye < 0 ? "top_left" : "top_right";
  return id.eye < 0 ? "bottom_left" : "bottom_right";
}

glm::dvec3 rayOrigin(const SosParams& params, PanoramaId id, double azimuth, double elevation) {
  return id.eye * params.rayOriginRadius(elevation) * horizontalRight(azimuth) +
         glm::dvec3(0.0, id.plane * params.halfHeight, 0.0);
}

HomogeneousPoint forwardMap(const SosParams& params, PanoramaId id, double azimuth, double elevation, double inverseDepth) {
  const glm::dvec3 a = rayOrigin(params, id, azimuth, elevation);
  return {inverseDepth * a + rayDirection(azimuth, elevation), inverseDepth};
}

std::optional<PanoramaSample> inverseMap(const SosParams& params, PanoramaId id, const HomogeneousPoint& point) {
  const auto q = relativeToPlane(params, id, point);
  if (!q) return std::nullopt;
  switch (params.profile) {
    case RadiusProfile::Cosine: return inverseCosine(params, id, *q);
    case RadiusProfile::Constant: return inverseConstant(params, id, *q);
    case RadiusProfile::PoleMerge: return inverseBisection(params, id, *q);
  }
  return std::nullopt;
}

std::optional<PanoramaSample> inverseMapIterative(const SosParams& params, PanoramaId id, const HomogeneousPoint& point) {
  const auto q = relativeToPlane(params, id, point);
  if (!q) return std::nullopt;
  return inverseBisection(params, id, *q);
}

}  // namespace sosvr
