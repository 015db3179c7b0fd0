#pragma once
// The parameters of a Stacked OmniStereo capture and the ray-origin radius profile r(φ) (DESIGN.md, "The SOS mapping").
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace sosvr {

/// How the ray-origin radius depends on elevation: `cosine` r = ρ cos φ (the paper's), `constant` r = ρ (plain ODS),
/// `pole_merge` r = ρ, tapering to 0 between two elevations (Blender Cycles' pole merge).
enum class RadiusProfile { Cosine, Constant, PoleMerge };

std::string_view radiusProfileName(RadiusProfile profile);
/// Parses "cosine", "constant" or "pole_merge"; throws sosvr::Error naming the accepted values otherwise.
RadiusProfile parseRadiusProfile(std::string_view name);

/// ρ, λ and the radius profile of one SOS. Construct freely, then call validate() before use: nothing is clamped silently.
struct SosParams {
  double radius = 0.20;       ///< ρ in meters (0 degenerates the SOS to plain panoramas).
  double halfHeight = 0.10;   ///< λ in meters: the two planes sit at y = ±λ.
  RadiusProfile profile = RadiusProfile::Cosine;
  double poleMergeFrom = 60.0 * std::numbers::pi / 180.0;  ///< radians; pole_merge only
  double poleMergeTo = 75.0 * std::numbers::pi / 180.0;    ///< radians; pole_merge only

  /// Throws sosvr::Error with a line naming the bad field when ρ or λ is negative or not finite, or the pole-merge
  /// angles are not 0 ≤ from < to ≤ π/2.
  void validate() const;

  /// Lines for values that are valid but unlikely to be meant (a unit slip): radius or half_height beyond 10 m, or
  /// half_height more than 10× the radius. Empty when nothing looks wrong.
  std::vector<std::string> plausibilityWarnings() const;

  /// The ray-origin radius r(φ) for elevation φ ∈ [−π/2, π/2].
  double rayOriginRadius(double elevation) const;
};

}  // namespace sosvr
