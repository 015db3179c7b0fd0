#pragma once
// Rigid poses of a frame in the world (position + orientation). Quaternions are written x, y, z, w (OpenXR order);
// glm's constructor takes w first, so build them only through quatFromXyzw.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace sosvr {

/// glm::dquat from components in OpenXR order (x, y, z, w).
inline glm::dquat quatFromXyzw(double x, double y, double z, double w) { return glm::dquat(w, x, y, z); }

/// The pose of a frame in the world: T_world_frame maps frame coordinates to world coordinates.
struct Pose {
  glm::dvec3 position{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};

  glm::dvec3 toWorld(const glm::dvec3& local) const { return position + orientation * local; }
  glm::dvec3 directionToWorld(const glm::dvec3& local) const { return orientation * local; }
};

/// A pose from user input: throws sosvr::Error when a component is not finite or the quaternion is zero or far from unit
/// length (|‖q‖ − 1| > 1e-2); a nearly unit quaternion is normalized.
Pose makePose(const glm::dvec3& position, const glm::dquat& orientation);

/// Parses "px,py,pz,qx,qy,qz,qw" through makePose; throws sosvr::Error naming the text on failure.
Pose parsePose(const char* text);

}  // namespace sosvr
