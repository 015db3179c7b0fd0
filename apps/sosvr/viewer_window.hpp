#pragma once
// What `sosvr view` draws into its window: the SOS from a head pose, one view filling the window (mono) or both
// eyes side by side, with the holes marked on request; text panels over it; the window's content read back for a
// screenshot.
#include <optional>
#include <vector>

#include "sosvr/core/data/sos_texels.hpp"
#include "sosvr/core/geometry/eye_camera.hpp"
#include "sosvr/core/render/render_mode.hpp"
#include "sosvr/core/render/render_settings.hpp"
#include "sosvr/gles/eye_stats.hpp"
#include "sosvr/gles/gpu_dataset.hpp"
#include "sosvr/gles/sos_renderer.hpp"
#include "sosvr/gles/stereo_output.hpp"
#include "sosvr/platform/window_context.hpp"

namespace sosvr::app {

using ViewerFrame = gles::StereoFrame;

class ViewerWindow {
 public:
  /// Opens the window and uploads the dataset; throws WindowError, EglError or GlError naming what failed.
  ViewerWindow(const platform::WindowOptions& window, const SosTexels& dataset, const RenderSettings& expected, double verticalFovDegrees);

  /// Renders `head` in `mode` into the window: mono, one view at the mode's head pose (interpupillary distance 0)
  /// filling the window; stereo, the two eyes of eyePoses side by side.
  ViewerFrame draw(const Pose& head, RenderMode mode, const RenderSettings& settings, bool stereo, bool markHoles);
  /// The window's content as drawn since the last present (linear RGB, top row first).
  ColorImage readWindow() const;
  /// A text panel over the window: uploaded once (when its text changes), drawn every frame with its top left at (x, y).
  struct Panel {
    gles::Texture2D texture{gles::NoCreate};
    int width = 0, height = 0;
  };
  Panel uploadPanel(const ColorImage& image) const;
  void drawPanel(const Panel& panel, int x, int y);
  void present() { context_.swapBuffers(); }

  std::vector<platform::WindowEvent> events() { return context_.window().pollEvents(); }
  void setTitle(const std::string& title) const { context_.window().setTitle(title); }
  int width() const { return context_.window().width(); }
  int height() const { return context_.window().height(); }
  const SosParams& params() const { return gpu_.params(); }

 private:
  /// The window's layout (mono or stereo) at its current size, made again when the size changed.
  gles::StereoOutput& output(bool stereo);

  platform::WindowContext context_;  // first: everything below needs its GL context
  double verticalFovDegrees_;
  gles::GpuSosDataset gpu_;
  gles::SosRenderer renderer_;
  std::optional<gles::StereoOutput> mono_, stereo_;
};

}  // namespace sosvr::app
