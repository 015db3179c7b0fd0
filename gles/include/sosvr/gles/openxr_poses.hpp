#pragma once
// OpenXR's poses and fields of view as sosvr's (DESIGN.md "OpenXR": they cross unchanged, XrPosef and XrFovf being
// sosvr's conventions), with what the runtime gives validated as user input is.
#include <string>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/geometry/pose.hpp"
#include "sosvr/platform/xr/openxr_headers.hpp"

namespace sosvr::gles {

/// Throws sosvr::Error "the OpenXR runtime gave <what> an invalid pose: …" for a non-finite or non-unit pose.
Pose poseFromXr(const XrPosef& pose, const std::string& what);
XrPosef poseToXr(const Pose& pose);
Fov fovFromXr(const XrFovf& fov);

}  // namespace sosvr::gles
