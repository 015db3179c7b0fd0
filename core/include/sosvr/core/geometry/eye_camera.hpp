#pragma once
// A pinhole eye camera with an asymmetric field of view given as four angles like OpenXR's XrFovf (DESIGN.md "Eye cameras").
#include <optional>

#include <glm/vec3.hpp>

#include "sosvr/core/geometry/homogeneous_point.hpp"
#include "sosvr/core/geometry/pose.hpp"

namespace sosvr {

/// Field of view as XrFovf: radians, left and down negative.
struct Fov {
  double angleLeft = 0.0;
  double angleRight = 0.0;
  double angleUp = 0.0;
  double angleDown = 0.0;

  /// A symmetric field of view from full horizontal and vertical angles in degrees.
  static Fov symmetricDegrees(double horizontal, double vertical);
  /// Throws sosvr::Error unless −π/2 < left < right < π/2 and −π/2 < down < up < π/2.
  void validate() const;
};

/// The default eye field of view, 100° × 110° (L,R,U,D = −50°, 50°, 55°, −55°): a DK2/CV1-class headset's eye, used by
/// render, make-scene's ground truth, bench, soak, analyze and the study. (eval's default is 90° square: there eye
/// and test panorama sample the sphere equally densely, so resampling rather than resolution is measured.)
inline constexpr const char* kDefaultEyeFovDegrees = "-50,50,55,-55";
inline Fov defaultEyeFov() { return Fov::symmetricDegrees(100.0, 110.0); }

/// Where a point lands in an eye image: continuous pixel coordinates (pixel (u, v) has its centre at (u + 0.5, v + 0.5))
/// and the Euclidean distance from the eye (∞ for points at infinity).
struct EyeProjection {
  double x = 0.0;
  double y = 0.0;
  double distance = 0.0;
};

/// An eye looking down its local −z with +y up, its image W × H pixels, row 0 at the top.
struct EyeCamera {
  Pose pose;
  Fov fov;
  int width = 0;
  int height = 0;

  /// Unit ray through continuous image coordinates (x, y), in eye coordinates.
  glm::dvec3 localRay(double x, double y) const;
  /// Unit world ray through the centre of pixel (u, v).
  glm::dvec3 pixelRay(int u, int v) const;
  /// The image position of a world point, or nothing when it lies behind the eye plane (or at the eye itself).
  std::optional<EyeProjection> project(const HomogeneousPoint& point) const;
};

}  // namespace sosvr
