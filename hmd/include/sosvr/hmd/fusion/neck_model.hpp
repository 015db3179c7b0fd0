#pragma once
// The eyes sit in front of and above the neck's pivot, so turning the head alone moves them (the paper notes this
// motion matters for parallax). Defaults: the Oculus SDK's neck-to-eye offsets, 7.5 cm up and 8.05 cm forward.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace sosvr::hmd {

struct NeckModel {
  glm::dvec3 pivot_to_eye{0.0, 0.075, -0.0805};  ///< the centre eye relative to the neck pivot, in the head frame

  /// The centre-eye position for a head orientation, relative to where it is when looking straight ahead.
  glm::dvec3 eyeOffset(const glm::dquat& q_world_head) const { return q_world_head * pivot_to_eye - pivot_to_eye; }
};

}  // namespace sosvr::hmd
