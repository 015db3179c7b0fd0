#pragma once
// Equirectangular pixel ↔ angle conventions of a panorama (DESIGN.md): pixel centres at (i + 0.5, j + 0.5), row 0 at the top,
// θ = 2π(j + 0.5)/w − π (centre column looks along −z, θ = +π/2 looks along +x), φ = π/2 − π(i + 0.5)/h.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace sosvr {

/// The size of one panorama and the mapping between its continuous pixel coordinates and (θ, φ).
/// Continuous coordinates: x ∈ [0, w) across, y ∈ [0, h) down; pixel (i, j) has its centre at (x, y) = (j + 0.5, i + 0.5).
struct PanoramaGrid {
  int width = 0;
  int height = 0;

  double azimuth(double x) const;    ///< θ of continuous column coordinate x
  double elevation(double y) const;  ///< φ of continuous row coordinate y
  double columnOf(double azimuth) const;   ///< x ∈ [0, w) of θ, wrapped across the seam
  double rowOf(double elevation) const;    ///< y of φ
  glm::dvec2 pixelOf(double azimuth, double elevation) const { return {columnOf(azimuth), rowOf(elevation)}; }
};

/// Unit ray direction r̂ = (cos φ sin θ, sin φ, −cos φ cos θ).
glm::dvec3 rayDirection(double azimuth, double elevation);
/// Horizontal right vector t̂ = (cos θ, 0, sin θ).
glm::dvec3 horizontalRight(double azimuth);
/// θ ∈ [−π, π) equal to `azimuth` modulo 2π.
double wrapAzimuth(double azimuth);

}  // namespace sosvr
