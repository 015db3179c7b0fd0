#include "sosvr/core/geometry/eye_camera.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "sosvr/core/error.hpp"

namespace sosvr {

Fov Fov::symmetricDegrees(double horizontal, double vertical) {
  const double h = horizontal * std::numbers::pi / 360.0;
  const double v = vertical * std::numbers::pi / 360.0;
  return {-h, h, v, -v};
}

void Fov::validate() const {
  const double limit = std::numbers::pi / 2.0;
  auto ok = [&](double a) { return std::isfinite(a) && a > -limit && a < limit; };
  if (!ok(angleLeft) || !ok(angleRight) || !ok(angleUp) || !ok(angleDown) || !(angleLeft < angleRight) ||
      !(angleDown < angleUp))
    throw Error("invalid field of view: need -90 < left < right < 90 and -90 < down < up < 90 degrees");
}

glm::dvec3 EyeCamera::localRay(double x, double y) const {
  const double tl = std::tan(fov.angleLeft), tr = std::tan(fov.angleRight);
  const double tu = std::tan(fov.angleUp), td = std::tan(fov.angleDown);
  return glm::normalize(glm::dvec3(tl + x / width * (tr - tl), tu - y / height * (tu - td), -1.0));
}

glm::dvec3 EyeCamera::pixelRay(int u, int v) const { return pose.directionToWorld(localRay(u + 0.5, v + 0.5)); }

std::optional<EyeProjection> EyeCamera::project(const HomogeneousPoint& point) const {
  // Eye coordinates of the homogeneous point: R⁻¹ (xyz − w·eye), still homogeneous with the same w.
  const glm::dvec3 local = glm::conjugate(pose.orientation) * (point.xyz - point.w * pose.position);
  if (!(local.z < 0.0)) return std::nullopt;
  const double tl = std::tan(fov.angleLeft), tr = std::tan(fov.angleRight);
  const double tu = std::tan(fov.angleUp), td = std::tan(fov.angleDown);
  const double px = local.x / -local.z, py = local.y / -local.z;
  EyeProjection out;
  out.x = (px - tl) / (tr - tl) * width;
  out.y = (tu - py) / (tu - td) * height;
  out.distance = point.w > 0.0 ? glm::length(local) / point.w : std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace sosvr
