#pragma once
// Where head poses come from at render time: one interface for the IMU fusion (+ neck model), a 6-DoF tracker, a
// trajectory file and the synthetic motions. Time is in seconds on the source's own clock (0 = its start).
#include "sosvr/core/geometry/pose.hpp"

namespace sosvr {

/// A head pose with how much to trust it: `stale` is set when the source has had no fresh data for longer than it
/// can predict (an unplugged device), and the pose is then the last one held still.
struct PoseEstimate {
  Pose pose;
  bool stale = false;
};

/// A source of centre-eye head poses (T_world_head), asked for the pose at a time, usually the photon time.
class PoseSource {
 public:
  virtual ~PoseSource() = default;
  virtual PoseEstimate estimate(double seconds) = 0;
};

}  // namespace sosvr
