#pragma once
// Scene points in homogeneous form so that points at infinity (stars, sky) are exact rather than a large sentinel.
#include <glm/vec3.hpp>

namespace sosvr {

/// A world point P = xyz / w. w = 0 is the point at infinity in direction xyz; w > 0 a finite point.
struct HomogeneousPoint {
  glm::dvec3 xyz{0.0};
  double w = 1.0;

  static HomogeneousPoint finite(const glm::dvec3& p) { return {p, 1.0}; }
  static HomogeneousPoint atInfinity(const glm::dvec3& direction) { return {direction, 0.0}; }
  bool isAtInfinity() const { return w == 0.0; }
  /// The Cartesian point; only meaningful when w > 0.
  glm::dvec3 cartesian() const { return xyz / w; }
};

}  // namespace sosvr
