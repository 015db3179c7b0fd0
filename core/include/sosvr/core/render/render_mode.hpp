#pragma once
// The six render modes of the paper's study: {3-DoF, 5-DoF, 6-DoF} × {mono, stereo}, numbered 1–6 in the paper's order.
#include <array>
#include <string_view>

#include "sosvr/core/geometry/pose.hpp"

namespace sosvr {

/// 1 mono-3dof, 2 stereo-3dof, 3 mono-5dof, 4 stereo-5dof, 5 mono-6dof, 6 stereo-6dof.
enum class RenderMode { Mono3Dof = 1, Stereo3Dof, Mono5Dof, Stereo5Dof, Mono6Dof, Stereo6Dof };

inline constexpr double kDefaultIpd = 0.064;

int degreesOfFreedom(RenderMode mode);  ///< 3, 5 or 6
bool isStereo(RenderMode mode);
std::string_view renderModeName(RenderMode mode);  ///< "mono-3dof" … "stereo-6dof"
/// Parses "1".."6" or a name such as "stereo-6dof"; throws sosvr::Error otherwise.
RenderMode parseRenderMode(std::string_view text);

/// The head pose as the mode lets the renderer see it: 3-DoF drops translation, 5-DoF drops vertical translation (y).
Pose filterHeadPose(const Pose& head, RenderMode mode);

/// Left and right eye poses: the filtered head pose moved ±ipd/2 along the head's local +x in stereo modes; both at the
/// head pose in mono modes. Throws sosvr::Error for a negative or non-finite ipd.
std::array<Pose, 2> eyePoses(const Pose& head, RenderMode mode, double ipd = kDefaultIpd);

/// Eye poses from the views a runtime gives (OpenXR: each with its own position and orientation): the views' centre
/// is filtered as filterHeadPose does; stereo modes keep each eye's offset from it (the runtime's IPD), mono modes
/// put both eyes at the centre. Orientations stay the views'.
std::array<Pose, 2> eyePosesFromViews(const std::array<Pose, 2>& views, RenderMode mode);

}  // namespace sosvr
