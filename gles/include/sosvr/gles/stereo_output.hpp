#pragma once
// A frame's eyes, set up in one place for every command that renders them (render, view, play, study, xr): each
// eye's camera from a head pose (its FOV, its buffer's size, the IPD), the part of it a lens never shows, the render
// of each eye with the caller's renderer, and where the eyes go: onto a screen (side by side, through each lens's
// distortion mesh, or one view filling it; a window, or a texture standing for a headset's panel), or each into its
// own image (read back by the caller) or a foreign target (an OpenXR swapchain image).
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <tuple>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/hidden_area_pass.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_screen.hpp"

namespace sosvr::gles {

/// One eye of a display: the angles its buffer covers, the buffer's size, and the lens in front of it.
struct DisplayEye {
  Fov fov;
  int width = 0, height = 0;
  /// The lens's distortion mesh onto the screen (StereoScreen::setLensMesh's layout); empty: the eye's image goes
  /// into its half of the screen as it is.
  std::vector<float> lensVertices;
  std::vector<std::uint32_t> lensIndices;
};

/// The triangles (HiddenArea's layout) of eye `side` that its lens never shows, for a buffer of width × height whose
/// shading reaches `marginPixels` beyond what the lens samples: from who knows the lens (a viewer profile's mesh, an
/// OpenXR runtime's visibility mask).
using HiddenTriangles = std::function<std::vector<glm::vec2>(int side, int width, int height, double marginPixels)>;

struct StereoLayout {
  /// Two eyes (left, right) side by side, or one view filling the screen at the head's own position (mono).
  std::vector<DisplayEye> eyes;
  double ipd = kDefaultIpd;
  HiddenTriangles hidden;  ///< empty: every pixel of each eye is shaded
};

/// A window without lenses, width × height: two eyes side by side (each its half) or one view filling it (mono), over
/// `verticalFovDegrees` and the horizontal angle square pixels give.
StereoLayout windowLayout(int width, int height, double verticalFovDegrees, bool stereo);

/// The eyes rendered in a frame.
struct StereoFrame {
  std::vector<EyeCamera> cameras;    ///< each eye's camera, in the order rendered
  std::vector<EyeStats> eyes;        ///< and its statistics
  double frameMs() const;            ///< the eyes' EyeStats::frameMs summed
  double holeFraction() const;       ///< the eyes' mean
};

class StereoOutput {
 public:
  /// Throws sosvr::Error for a layout of neither one nor two eyes or an eye without pixels, GlError for a lens mesh
  /// the driver refuses.
  explicit StereoOutput(StereoLayout layout);

  std::size_t eyeCount() const { return layout_.eyes.size(); }
  const DisplayEye& eye(int side) const { return layout_.eyes.at(static_cast<std::size_t>(side)); }
  /// A frame's own camera for eye `side` (a trajectory row's, or where an OpenXR runtime puts the view this frame);
  /// the hidden area follows the size.
  void setEye(int side, const Fov& fov, int width, int height);

  /// The eyes' poses for `head` in `mode` at the layout's IPD (mono: the mode's head pose, IPD 0).
  std::vector<Pose> eyePoses(const Pose& head, RenderMode mode) const;
  EyeCamera camera(int side, const Pose& eye) const;

  /// What the lens never shows of eye `side` when rendered with `settings` (built once per buffer size and margin),
  /// or nullptr where the layout has none.
  const HiddenArea* hiddenArea(int side, const RenderSettings& settings);
  /// Forgets the hidden areas built (the runtime changed its visibility mask): the next frame asks again.
  void invalidateHiddenAreas() { hiddenAreas_.clear(); }

  /// Where the eyes go from now on: `screen` (nullptr: each eye stays in the renderer's output, or goes into the
  /// destination its renderEye names). The screen must outlive the frames drawn onto it.
  void setScreen(const std::optional<ScreenTarget>& screen) { screen_ = screen; }
  /// An sRGB8 texture of width × height standing for a headset's panel, owned here, as the screen.
  void useOffscreenScreen(int width, int height);
  /// The offscreen screen's content (linear, top row first).
  ColorImage readOffscreenScreen() const;

  /// Renders eye `side` at `eye` with `renderer` (its hidden area set, unset after) into the renderer's output or
  /// `destination` (rows in `order`), then draws it onto the screen (render clears it first).
  EyeStats renderEye(SosRenderer& renderer, int side, const Pose& eye, const RenderSettings& settings,
                     const RenderTarget* destination = nullptr, RowOrder order = RowOrder::TopDown);
  /// Clears the screen and renders the eyes `sides` (all of them when empty) of `head` in `mode`; `afterEye` runs after each eye's render
  /// (while the renderer still holds it, for readbacks).
  using AfterEye = std::function<void(int side, const EyeCamera& camera, const EyeStats& stats)>;
  StereoFrame render(SosRenderer& renderer, const Pose& head, RenderMode mode, const RenderSettings& settings,
                     std::span<const int> sides = {}, const AfterEye& afterEye = {});

  /// The screen in one colour (the rest between stimuli, the start of a frame drawn by hand).
  void clearScreen(const glm::vec3& colour) const;
  /// An eye image (sRGB8) of something else than the SOS (a panel in the world) where eye `side` goes on the screen.
  void drawOnScreen(int side, const Texture2D& image) const;
  /// An image (sRGB8, row 0 at the top) over the screen at (x, y) from its top left.
  void drawImage(const Texture2D& image, int x, int y, int width, int height) const;

 private:
  StereoLayout layout_;
  StereoScreen stereoScreen_;
  std::optional<ScreenTarget> screen_;
  Texture2D offscreen_{NoCreate};
  Framebuffer offscreenFramebuffer_{NoCreate};
  // By eye, buffer size and margin (hiddenAreaMarginPixels).
  std::map<std::tuple<int, int, int, double>, HiddenArea> hiddenAreas_;
};

}  // namespace sosvr::gles
