#pragma once
// Forward (panorama ray + depth → world point) and inverse (world point → panorama ray + depth) maps of the SOS
// (DESIGN.md "Coordinates and the SOS mapping"). Double precision; gles/shaders/sos_geometry.glsl holds the float twin.
#include <array>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>

#include "sosvr/core/geometry/homogeneous_point.hpp"
#include "sosvr/core/geometry/sos_params.hpp"

namespace sosvr {

/// One of the four panoramas: eye e ∈ {−1 left, +1 right} × plane s ∈ {−1 bottom, +1 top}.
struct PanoramaId {
  int eye = -1;
  int plane = 1;
  bool operator==(const PanoramaId&) const = default;
};

/// The four panoramas in sos.json order: top_left, top_right, bottom_left, bottom_right.
inline constexpr std::array<PanoramaId, 4> kPanoramas = {
    PanoramaId{-1, 1}, PanoramaId{1, 1}, PanoramaId{-1, -1}, PanoramaId{1, -1}};
/// "top_left", "top_right", "bottom_left" or "bottom_right".
std::string_view panoramaName(PanoramaId id);

/// A ray of a panorama and the depth along it: where a scene point is recorded.
struct PanoramaSample {
  double azimuth = 0.0;       ///< θ ∈ [−π, π)
  double elevation = 0.0;     ///< φ ∈ [−π/2, π/2]
  double inverseDepth = 0.0;  ///< 1/d, d measured along r̂ from the ray origin A; 0 means d = ∞
};

/// Ray origin A = e·r(φ)·t̂ + (0, s·λ, 0).
glm::dvec3 rayOrigin(const SosParams& params, PanoramaId id, double azimuth, double elevation);

/// P = A + d·r̂ in homogeneous form (w = 1/d), so d = ∞ is exact.
HomogeneousPoint forwardMap(const SosParams& params, PanoramaId id, double azimuth, double elevation, double inverseDepth);

/// The ray of panorama `id` that records `point`, or nothing when no ray of that panorama passes through it
/// (inside the ray-origin circle for constant / pole_merge, or the point is a ray origin itself).
/// Closed form for cosine and constant; a bracketed solve for pole_merge.
std::optional<PanoramaSample> inverseMap(const SosParams& params, PanoramaId id, const HomogeneousPoint& point);

/// The same inverse by bisection on φ for any profile, independent of the closed form; used to check it.
std::optional<PanoramaSample> inverseMapIterative(const SosParams& params, PanoramaId id, const HomogeneousPoint& point);

}  // namespace sosvr
