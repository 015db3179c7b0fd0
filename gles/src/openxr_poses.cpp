#include "sosvr/gles/openxr_poses.hpp"

#include "sosvr/core/error.hpp"

namespace sosvr::gles {

Pose poseFromXr(const XrPosef& p, const std::string& what) {
  try {
    return makePose({p.position.x, p.position.y, p.position.z},
                    glm::dquat(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z));
  } catch (const Error& e) {
    throw Error("the OpenXR runtime gave " + what + " an invalid pose: " + e.what());
  }
}

XrPosef poseToXr(const Pose& p) {
  XrPosef out{};
  out.orientation = {static_cast<float>(p.orientation.x), static_cast<float>(p.orientation.y), static_cast<float>(p.orientation.z),
                     static_cast<float>(p.orientation.w)};
  out.position = {static_cast<float>(p.position.x), static_cast<float>(p.position.y), static_cast<float>(p.position.z)};
  return out;
}

Fov fovFromXr(const XrFovf& f) { return Fov{f.angleLeft, f.angleRight, f.angleUp, f.angleDown}; }

}  // namespace sosvr::gles
