#pragma once
// The head of an interactive viewer (sosvr view): turned by pointer drags and held arrow keys, moved by held movement
// keys at a speed, on the viewer's clock. Holds are integrated from their own press and release times, so a key held
// for one second moves the head by exactly the speed, however the frames fall.
#include <array>

#include "sosvr/core/geometry/pose.hpp"

namespace sosvr {

/// What a held key does: move along the head's horizontal forward, right or the world's up, or turn.
enum class Hold { Forward, Back, Left, Right, Down, Up, TurnLeft, TurnRight, TurnUp, TurnDown };
inline constexpr int kHoldCount = 10;

struct FreeLookSettings {
  double radiansPerPixel = 0.25 * 3.14159265358979323846 / 180.0;       ///< a drag's turn per window pixel (0.25°)
  double turnRadiansPerSecond = 60.0 * 3.14159265358979323846 / 180.0;  ///< a held arrow key's rate
  double metresPerSecond = 0.25;  ///< a held movement key's speed (a slow lean; the viewing volume is 40 cm wide)
};

class FreeLook {
 public:
  explicit FreeLook(FreeLookSettings settings = {});

  /// A drag by (dx, dy) window pixels at `seconds`: right turns right, down looks down; pitch stops at ±89°.
  void drag(double dxPixels, double dyPixels, double seconds);
  /// A key of `hold` went down or up at `seconds` on the viewer's clock (a repeated press changes nothing).
  void press(Hold hold, double seconds);
  void release(Hold hold, double seconds);
  /// Releases every hold at `seconds` (the window lost its keys, or a reset).
  void releaseAll(double seconds);
  /// Back to the SOS centre, looking forward (−z), nothing held.
  void reset();

  /// Multiplies the movement speed from `seconds` on (a speed key); it stays within [1/16, 16] of the setting's.
  void scaleSpeed(double factor, double seconds);
  double metresPerSecond() const { return speed_; }

  /// The head at `seconds`, with what is held moving it until then.
  Pose pose(double seconds) const;
  double yaw(double seconds) const;    ///< radians about +y (positive turns left)
  double pitch(double seconds) const;  ///< radians, positive looks up

 private:
  struct State {
    glm::dvec3 position{0.0};
    double yaw = 0.0, pitch = 0.0;
  };
  State at(double seconds) const;  // the committed state with every hold applied up to `seconds`
  void commit(double seconds);     // makes at(seconds) the committed state; the holds go on from `seconds`

  FreeLookSettings settings_;
  double speed_;
  State committed_;
  std::array<bool, kHoldCount> held_{};
  std::array<double, kHoldCount> since_{};  // when each held key went down (or was last committed)
};

}  // namespace sosvr
