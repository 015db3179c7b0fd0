#include "sosvr/core/geometry/sos_params.hpp"

#include <cmath>
#include <cstdio>

#include "sosvr/core/error.hpp"

namespace sosvr {

std::string_view radiusProfileName(RadiusProfile profile) {
  switch (profile) {
    case RadiusProfile::Cosine: return "cosine";
    case RadiusProfile::Constant: return "constant";
    case RadiusProfile::PoleMerge: return "pole_merge";
  }
  return "unknown";
}

RadiusProfile parseRadiusProfile(std::string_view name) {
  if (name == "cosine") return RadiusProfile::Cosine;
  if (name == "constant") return RadiusProfile::Constant;
  if (name == "pole_merge") return RadiusProfile::PoleMerge;
  throw Error("unknown radius profile '" + std::string(name) + "' (expected cosine, constant or pole_merge)");
}

std::vector<std::string> SosParams::plausibilityWarnings() const {
  auto metres = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return std::string(text);
  };
  std::vector<std::string> out;
  constexpr double kLargest = 10.0;
  if (radius > kLargest) out.push_back("radius " + metres(radius) + " m is beyond 10 m (SOS lengths are metres)");
  if (halfHeight > kLargest) out.push_back("half_height " + metres(halfHeight) + " m is beyond 10 m (SOS lengths are metres)");
  if (halfHeight > 10.0 * radius && radius > 0.0)
    out.push_back("half_height " + metres(halfHeight) + " m is more than 10 times the radius " + metres(radius) +
                  " m (SOS lengths are metres)");
  return out;
}

void SosParams::validate() const {
  if (!std::isfinite(radius) || radius < 0.0)
    throw Error("invalid SOS radius " + std::to_string(radius) + ": must be a finite number >= 0 meters");
  if (!std::isfinite(halfHeight) || halfHeight < 0.0)
    throw Error("invalid SOS half height " + std::to_string(halfHeight) + ": must be a finite number >= 0 meters");
  if (profile != RadiusProfile::Cosine && profile != RadiusProfile::Constant && profile != RadiusProfile::PoleMerge)
    throw Error("invalid SOS radius profile value " + std::to_string(static_cast<int>(profile)));
  if (profile == RadiusProfile::PoleMerge) {
    const double halfPi = std::numbers::pi / 2.0;
    if (!std::isfinite(poleMergeFrom) || !std::isfinite(poleMergeTo) || poleMergeFrom < 0.0 ||
        poleMergeTo > halfPi || !(poleMergeFrom < poleMergeTo))
      throw Error("invalid pole_merge angles: need 0 <= from < to <= 90 degrees");
  }
}

double SosParams::rayOriginRadius(double elevation) const {
  switch (profile) {
    case RadiusProfile::Cosine: return radius * std::cos(elevation);
    case RadiusProfile::Constant: return radius;
    case RadiusProfile::PoleMerge: {
      const double a = std::abs(elevation);
      if (a <= poleMergeFrom) return radius;
      if (a >= poleMergeTo) return 0.0;
      return radius * std::cos(std::numbers::pi / 2.0 * (a - poleMergeFrom) / (poleMergeTo - poleMergeFrom));
    }
  }
  return radius;
}

}  // namespace sosvr
