#pragma once
// A headset's optics and screen, from a JSON file (profiles/*.json, documented in docs/hmd.md), and the per-eye
// mapping between screen positions and eye-buffer directions that the distortion mesh is built from.
//
// Per eye the viewport is half the screen (left eye on the left). Its lens centre sits lens_separation/2 from the
// screen's middle, at lens_center_y_m above the bottom edge. A screen point δ metres from the lens centre has the
// normalized radius r_d = |δ| / radius_scale_m; the lens shows it at r_u = model(r_d) · chromatic[channel]; its
// direction in the eye's frame has the tangent δ̂ · r_u · radius_scale_m / image_distance_m.
#include <array>
#include <cstddef>
#include <span>
#include <string>

#include <glm/vec2.hpp>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/hmd/optics/lens_model.hpp"

namespace sosvr::hmd {

enum class Eye { Left, Right };

struct ViewerProfile {
  std::string name;
  LensModel lens;
  std::array<double, 3> chromatic{1.0, 1.0, 1.0};  ///< image-radius scale of red, green, blue
  int screen_width_px = 0, screen_height_px = 0;  ///< both eyes
  double screen_width_m = 0.0, screen_height_m = 0.0;
  double lens_separation_m = 0.0;
  double lens_center_y_m = 0.0;
  double radius_scale_m = 0.0;     ///< the radius that normalizes the lens polynomial
  double image_distance_m = 0.0;   ///< turns an image radius into a tangent (sets the field of view)

  double viewportWidthM() const { return screen_width_m / 2; }
  glm::dvec2 lensCenterM(Eye eye) const;  ///< in the eye's viewport, metres from its bottom-left corner
};

/// Parses and checks a profile; throws sosvr::Error("<source>: …") naming the key for a missing or wrong field, a
/// lens that is not monotonic over the screen, or non-positive sizes.
ViewerProfile parseViewerProfile(std::span<const std::byte> json, const std::string& source);
ViewerProfile readViewerProfile(const std::string& path);

/// Screen point (the eye viewport's NDC, x right, y up, in [-1, 1]) → tangent of the eye-frame direction (x right,
/// y up) that the lens shows there in `channel` (0 red, 1 green, 2 blue).
glm::dvec2 tangentFromScreen(const ViewerProfile& profile, Eye eye, glm::dvec2 ndc, int channel);
/// The inverse: where on the screen (viewport NDC) a direction appears in `channel`.
glm::dvec2 screenFromTangent(const ViewerProfile& profile, Eye eye, glm::dvec2 tangent, int channel);

/// The eye buffer's field of view: the green channel's directions at the viewport's edge midpoints through the
/// lens centre (corners beyond it are black, as in the Oculus SDK's default).
Fov eyeFov(const ViewerProfile& profile, Eye eye);
/// Eye-buffer texture coordinates of a tangent for that FOV (u right, v down from the top row, DESIGN.md's pixels).
glm::dvec2 eyeUvFromTangent(const Fov& fov, glm::dvec2 tangent);
glm::dvec2 tangentFromEyeUv(const Fov& fov, glm::dvec2 uv);

}  // namespace sosvr::hmd
