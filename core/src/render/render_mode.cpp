#include "sosvr/core/render/render_mode.hpp"

#include <cmath>
#include <string>

#include "sosvr/core/error.hpp"

namespace sosvr {

int degreesOfFreedom(RenderMode mode) {
  switch (mode) {
    case RenderMode::Mono3Dof:
    case RenderMode::Stereo3Dof: return 3;
    case RenderMode::Mono5Dof:
    case RenderMode::Stereo5Dof: return 5;
    case RenderMode::Mono6Dof:
    case RenderMode::Stereo6Dof: return 6;
  }
  return 6;
}

bool isStereo(RenderMode mode) { return static_cast<int>(mode) % 2 == 0; }

std::string_view renderModeName(RenderMode mode) {
  static constexpr std::string_view kNames[] = {"mono-3dof", "stereo-3dof", "mono-5dof",
                                                "stereo-5dof", "mono-6dof", "stereo-6dof"};
  return kNames[static_cast<int>(mode) - 1];
}

RenderMode parseRenderMode(std::string_view text) {
  if (text.size() == 1 && text[0] >= '1' && text[0] <= '6') return static_cast<RenderMode>(text[0] - '0');
  for (int m = 1; m <= 6; ++m)
    if (renderModeName(static_cast<RenderMode>(m)) == text) return static_cast<RenderMode>(m);
  throw Error("unknown render mode '" + std::string(text) + "' (expected 1-6 or mono|stereo-3dof|5dof|6dof)");
}

Pose filterHeadPose(const Pose& head, RenderMode mode) {
  Pose out = head;
  switch (degreesOfFreedom(mode)) {
    case 3: out.position = glm::dvec3(0.0); break;
    case 5: out.position.y = 0.0; break;
    default: break;
  }
  return out;
}

std::array<Pose, 2> eyePoses(const Pose& head, RenderMode mode, double ipd) {
  if (!std::isfinite(ipd) || ipd < 0.0) throw Error("invalid IPD " + std::to_string(ipd) + ": must be >= 0 meters");
  const Pose centre = filterHeadPose(head, mode);
  const double half = isStereo(mode) ? 0.5 * ipd : 0.0;
  std::array<Pose, 2> eyes{centre, centre};
  eyes[0].position = centre.toWorld({-half, 0.0, 0.0});
  eyes[1].position = centre.toWorld({half, 0.0, 0.0});
  return eyes;
}

std::array<Pose, 2> eyePosesFromViews(const std::array<Pose, 2>& views, RenderMode mode) {
  const glm::dvec3 centre = 0.5 * (views[0].position + views[1].position);
  const glm::dvec3 filtered = filterHeadPose(Pose{centre, views[0].orientation}, mode).position;
  std::array<Pose, 2> eyes = views;
  for (Pose& eye : eyes) eye.position = isStereo(mode) ? filtered + (eye.position - centre) : filtered;
  return eyes;
}

}  // namespace sosvr
