#pragma once
// Head (or eye) trajectories as CSV (DESIGN.md "Files"): header `t,px,py,pz,qx,qy,qz,qw`, optionally with a `name`
// column (ground-truth pose lists). Parsing is a pure function over bytes with line-numbered errors.
#include <cstddef>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/geometry/pose.hpp"

namespace sosvr {

/// One timed pose; `name` is empty unless the file has a name column.
/// The eye camera a row may carry (`sosvr view`'s screenshots do): the FOV and the image size it was seen with.
struct TrajectoryCamera {
  Fov fov;
  int width = 0, height = 0;
};

struct TrajectorySample {
  std::string name;
  double t = 0.0;
  Pose pose;
  std::optional<TrajectoryCamera> camera = std::nullopt;  ///< with the columns fov_left,fov_right,fov_up,fov_down (degrees),width,height
};

/// Parses the CSV. Throws sosvr::Error("<source>:<line>: …") for a missing or unknown header column, a wrong field
/// count, a non-numeric or non-finite value, a bad quaternion (see makePose), time going backwards, or camera
/// columns given only in part, with an invalid FOV (Fov::validate) or a size not a whole number in 1..16384.
std::vector<TrajectorySample> parseTrajectoryCsv(std::span<const std::byte> text, const std::string& source);

/// A smooth seated-viewer head motion sampled at `rateHz` (90: a headset's): a figure-eight sway within the SOS viewing
/// volume (radius and half height scaled by 0.8), a slow look-around in yaw and a little pitch. Frame k is at
/// t = k / rateHz s.
std::vector<TrajectorySample> syntheticTrajectory(int frames, double radius = 0.2, double halfHeight = 0.1, double rateHz = 90.0);

/// Writes the CSV with full double precision; the name column comes first when `withNames`, the camera columns
/// follow where every sample has a camera.
std::string formatTrajectoryCsv(const std::vector<TrajectorySample>& samples, bool withNames);

}  // namespace sosvr
