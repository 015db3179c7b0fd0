#pragma once
// Random viewpoints for ground truth and evaluation: positions in the SOS viewing cylinder (`volume`) or from the
// paper's sedentary head-motion distribution (`head90`), orientations with the view direction uniform on the sphere.
#include <cstdint>
#include <string_view>
#include <vector>

#include "sosvr/core/geometry/pose.hpp"
#include "sosvr/core/geometry/sos_params.hpp"

namespace sosvr {

/// `Volume`: uniform in the cylinder of radius ρ and half height λ. `Head90`: horizontal offset Rayleigh-distributed
/// with 90% within 0.30 m, vertical normal with 90% within ±0.085 m (the paper's Fig. 4).
enum class ViewpointRegion { Volume, Head90 };

ViewpointRegion parseViewpointRegion(std::string_view name);  ///< "volume" or "head90"; throws sosvr::Error

inline constexpr double kHead90HorizontalP90 = 0.30;
inline constexpr double kHead90VerticalP90 = 0.085;

/// `count` poses from `seed`; the same arguments give the same poses on every run.
std::vector<Pose> randomViewpoints(int count, std::uint64_t seed, const SosParams& params, ViewpointRegion region);

}  // namespace sosvr
