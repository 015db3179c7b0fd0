#pragma once
// What the viewer sees in an interactive session or playback: a window (desktop, or fullscreen on the headset's
// monitor) showing both eyes side by side, predistorted for the headset's lenses when a viewer profile is given. It
// shows a stimulus (an SOS rendered in a study mode by the caller's renderer: a still's, or a sequence player's), a
// blank rest screen, or a panel in the world (the rating screen).
#include <array>
#include <map>
#include <optional>
#include <vector>

#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/panel_pass.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_output.hpp"
#include "sosvr/hmd/optics/distortion_mesh.hpp"
#include "sosvr/hmd/optics/viewer_profile.hpp"
#include "sosvr/platform/window_context.hpp"

namespace sosvr::app {

struct HeadsetDisplayOptions {
  platform::WindowOptions window;
  std::optional<hmd::ViewerProfile> viewer;  ///< predistort for these lenses (the window takes the screen's size)
  int distortGrid = hmd::kDefaultDistortionGrid;
  double verticalFovDegrees = 90.0;  ///< without a viewer profile: each eye gets half the window, square pixels
  bool vsync = true;
};

class HeadsetDisplay {
 public:
  /// Opens the window and makes its GL context current (renderers are made after it); throws WindowError, EglError
  /// or GlError naming what failed.
  explicit HeadsetDisplay(const HeadsetDisplayOptions& options);

  /// Renders both eyes of `head` in `mode` with `renderer` (each eye buffer its half of the window, or the size the
  /// viewer profile asks for; RenderSettings::eyeScale renders it smaller or larger inside) and presents them;
  /// returns the frame's render time in milliseconds.
  double showStimulus(gles::SosRenderer& renderer, const Pose& head, RenderMode mode, const RenderSettings& settings);
  /// The rest between stimuli: a uniform grey.
  void showBlank();
  /// A world-fixed panel seen from `head` in stereo.
  void showPanel(const Pose& head, const gles::WorldPanel& panel, const gles::Texture2D& image);

  std::vector<platform::WindowEvent> events() { return context_.window().pollEvents(); }
  void setTitle(const std::string& title) const { context_.window().setTitle(title); }

 private:
  platform::WindowContext context_;  // first: everything below needs its GL context
  gles::StereoOutput output_;         // the window as its screen
  gles::PanelPass panel_;
};

}  // namespace sosvr::app
