#pragma once
// Radial lens models on normalized radii (a lens-centred distance divided by the profile's radius scale):
//   panotools  r_u = r_d · (d + c·r_d + b·r_d² + a·r_d³)     screen → image, as OpenHMD's universal shader
//   cardboard  r_d = r_u · (1 + k1·r_u² + k2·r_u⁴)            image → screen, as the Cardboard SDK
// r_d is where a point lies on the screen, r_u where it appears in the undistorted (eye-buffer) image. Each model is
// explicit one way; the other way is solved numerically (Newton inside a bisection bracket: it cannot leave the
// bracket, where the Cardboard SDK's secant iteration for the same inversion can).
#include <array>

namespace sosvr::hmd {

enum class LensModelKind { Panotools, Cardboard };

struct LensModel {
  LensModelKind kind = LensModelKind::Panotools;
  std::array<double, 4> panotools{0.0, 0.0, 0.0, 1.0};  ///< a, b, c, d (identity: d = 1)
  std::array<double, 2> cardboard{0.0, 0.0};            ///< k1, k2

  /// Screen radius → image radius.
  double undistortedRadius(double distortedRadius) const;
  /// Image radius → screen radius.
  double distortedRadius(double undistortedRadius) const;
  /// False when the explicit direction stops increasing before `maxRadius` (the inverse would not be unique).
  bool monotonicUpTo(double maxRadius) const;
};

}  // namespace sosvr::hmd
