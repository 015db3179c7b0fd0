#include "sosvr/core/geometry/pose.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr {

Pose makePose(const glm::dvec3& position, const glm::dquat& orientation) {
  if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z))
    throw Error("invalid pose: position is not finite");
  const double norm = std::sqrt(orientation.x * orientation.x + orientation.y * orientation.y +
                                orientation.z * orientation.z + orientation.w * orientation.w);
  if (!std::isfinite(norm)) throw Error("invalid pose: quaternion is not finite");
  if (norm == 0.0) throw Error("invalid pose: quaternion is zero");
  if (std::abs(norm - 1.0) > 1e-2)
    throw Error("invalid pose: quaternion length " + std::to_string(norm) + " is not close to 1");
  return Pose{position, orientation / norm};
}

Pose parsePose(const char* text) {
  double v[7];
  const char* p = text;
  for (int i = 0; i < 7; ++i) {
    char* end = nullptr;
    errno = 0;
    v[i] = std::strtod(p, &end);
    if (end == p || errno == ERANGE)
      throw Error(std::string("invalid pose '") + text + "': expected px,py,pz,qx,qy,qz,qw");
    p = end;
    if (i < 6) {
      if (*p != ',') throw Error(std::string("invalid pose '") + text + "': expected px,py,pz,qx,qy,qz,qw");
      ++p;
    }
  }
  if (*p != '\0') throw Error(std::string("invalid pose '") + text + "': trailing characters");
  try {
    return makePose({v[0], v[1], v[2]}, quatFromXyzw(v[3], v[4], v[5], v[6]));
  } catch (const Error& e) {
    throw Error(std::string("pose '") + text + "': " + e.what());
  }
}

}  // namespace sosvr
